#!/usr/bin/env python3
"""scripts/pp_windows.py on hand-written metrics files (run by CTest)."""
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = os.path.join(HERE, "..", "..", "scripts")
sys.path.insert(0, SCRIPTS)
import pp_windows  # noqa: E402


def write_run(root, name, rows):
    d = os.path.join(root, name)
    os.makedirs(d)
    with open(os.path.join(d, "metrics.csv"), "w") as f:
        f.write("update,env_steps_taken,gate_open\n")
        for update, steps, gate in rows:
            f.write("%d,%g,%g\n" % (update, steps, gate))
    return d


class PpWindowsTest(unittest.TestCase):
    def test_windows_are_right_closed_and_gates_start_late(self):
        rows = [{"update": u, "env_steps_taken": s, "gate_open": g}
                for u, s, g in [(50, 80, 1), (100, 70, 1), (150, 60, 0.5), (200, 40, 0.25),
                                (250, 30, 0.75)]]
        # Window 100: (0,100] holds 50 and 100, (100,200] holds 150 and 200, (200,300] holds 250.
        wins = pp_windows.windows(rows, 100, "env_steps_taken", gates_from=100)
        self.assertEqual(wins, [(50, 100, 75.0, None), (150, 200, 50.0, 0.375),
                                (250, 250, 30.0, 0.75)])

    def test_table_pads_a_shorter_run_and_labels_rows(self):
        with tempfile.TemporaryDirectory() as root:
            a = write_run(root, "a", [(1, 10, 1), (2, 20, 1), (3, 30, 0.5), (4, 50, 0.5)])
            b = write_run(root, "b", [(1, 4, 1), (2, 6, 1), (3, 9, 0.2)])
            out = subprocess.run(
                [sys.executable, os.path.join(SCRIPTS, "pp_windows.py"), "--window", "2",
                 "--gates-from", "2", "--label", "long", "--label", "short", a, b],
                check=True, capture_output=True, text=True).stdout
        self.assertIn("| updates | 1-2 | 3-4 |", out)
        self.assertIn("| long | 15.00 | 40.00 (50%) |", out)
        self.assertIn("| short | 5.00 | 9.00 (20%) |", out)

    def test_bad_input_is_named(self):
        with tempfile.TemporaryDirectory() as root:
            run = write_run(root, "a", [(1, 10, 1)])
            script = os.path.join(SCRIPTS, "pp_windows.py")
            missing = subprocess.run([sys.executable, script, os.path.join(root, "nope")],
                                     capture_output=True, text=True)
            self.assertNotEqual(missing.returncode, 0)
            self.assertIn("no metrics file", missing.stderr)
            column = subprocess.run([sys.executable, script, "--column", "reward", run],
                                    capture_output=True, text=True)
            self.assertNotEqual(column.returncode, 0)
            self.assertIn("no column 'reward'", column.stderr)


if __name__ == "__main__":
    unittest.main()
