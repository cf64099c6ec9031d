#!/usr/bin/env python3
"""scripts/pp_spread.py on hand-built 4x4 replays (run by CTest).

Cells are (row, col); the window of a predator at vision 1 is the 3x3 block around it, cut at the
border. The spreads and coverages below are worked out by hand in the comments.
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "pp_spread.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
import pp_spread  # noqa: E402


def write_replay(path, trail, prey, success, dim=4, vision=1):
    """A Predator-Prey replay whose step t holds the predators' cells trail[t]."""
    rows = [{"schema": "tarmac-replay", "max_steps": len(trail),
             "env": {"name": "predator_prey", "params": {}},
             "scene": {"dim": dim, "vision": vision, "predators": len(trail[0]),
                       "prey": list(prey), "prey_comm": False}}]
    rows += [{"t": t, "agents": [{"pos": list(p)} for p in cells]}
             for t, cells in enumerate(trail)]
    rows.append({"footer": True, "success": success, "final_positions": [list(p) for p in trail[-1]],
                 "metrics": {"steps_taken": float(len(trail))}})
    with open(path, "w") as f:
        for r in rows:
            f.write(json.dumps(r) + "\n")


class PredatorPreySpreadTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        d = self.dir.name
        # Episode 0: prey at (3,3). Predators at (0,0) and (0,3), then (1,0) and (1,3), then
        # (2,1) and (2,2), which sees (3,3) at step 2. Spread: 3 at t = 0, 3 at t = 1.
        # Seen at t = 0: rows 0-1 of columns 0-1 and 2-3, 8 cells of 16 (0.5); at t = 1 rows 0-2
        # of the same columns, 12 cells (0.75). Sighted at t = 2, so not searching there.
        self.a = os.path.join(d, "episode_0000.jsonl")
        write_replay(self.a, [[(0, 0), (0, 3)], [(1, 0), (1, 3)], [(2, 1), (2, 2)]], (3, 3),
                     success=True)
        # Episode 1: prey at (3,0), never in a window: both predators stay on row 0 at (0,1)
        # and (0,2), 1 cell apart, seeing rows 0-1 (8 cells, 0.5) at every step. Failed.
        self.b = os.path.join(d, "episode_0001.jsonl")
        write_replay(self.b, [[(0, 1), (0, 2)]] * 3, (3, 0), success=False)

    def tearDown(self):
        self.dir.cleanup()

    def test_spread_coverage_and_failures(self):
        out = pp_spread.measure([self.a, self.b], [0, 1, 2, 5])
        self.assertEqual((out["episodes"], out["failed"], out["never_seen"]), (2, 1, 1))
        t0, t1, t2, t5 = (out["steps"][t] for t in (0, 1, 2, 5))
        # t = 0 and 1: both searching; spread (3 + 1) / 2, coverage (0.5 + 0.5) / 2 and
        # (0.75 + 0.5) / 2.
        self.assertEqual(t0["searching"], 2)
        self.assertAlmostEqual(t0["spread"], 2.0)
        self.assertAlmostEqual(t0["coverage"], 0.5)
        self.assertAlmostEqual(t1["spread"], 2.0)
        self.assertAlmostEqual(t1["coverage"], 0.625)
        # t = 2: episode 0 has seen the prey; episode 1 alone.
        self.assertEqual(t2["searching"], 1)
        self.assertAlmostEqual(t2["spread"], 1.0)
        self.assertAlmostEqual(t2["coverage"], 0.5)
        # t = 5: no episode is that long.
        self.assertEqual(t5, {"searching": 0, "spread": None, "coverage": None})

    def test_a_failure_that_saw_the_prey_is_not_never_seen(self):
        c = os.path.join(self.dir.name, "episode_0002.jsonl")
        # The prey at (1,1) is in the window of (0,0) from the start, yet the episode fails.
        write_replay(c, [[(0, 0), (3, 3)]] * 2, (1, 1), success=False)
        out = pp_spread.measure([c], [0])
        self.assertEqual((out["failed"], out["never_seen"]), (1, 0))
        self.assertEqual(out["steps"][0]["searching"], 0)

    def test_command_line(self):
        res = subprocess.run([sys.executable, SCRIPT, self.dir.name, "--steps", "0,2", "--json"],
                             capture_output=True, text=True, check=True)
        out = json.loads(res.stdout)
        self.assertEqual(out["steps"]["2"]["searching"], 1)
        res = subprocess.run([sys.executable, SCRIPT, self.dir.name, "--steps", "0,x"],
                             capture_output=True, text=True)
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("--steps", res.stderr)
        other = tempfile.TemporaryDirectory()
        with open(os.path.join(other.name, "episode_0000.jsonl"), "w") as f:
            f.write(json.dumps({"env": {"name": "traffic_junction"}}) + "\n")
        res = subprocess.run([sys.executable, SCRIPT, other.name], capture_output=True, text=True)
        other.cleanup()
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("not a Predator-Prey replay", res.stderr)
        empty = tempfile.TemporaryDirectory()
        res = subprocess.run([sys.executable, SCRIPT, empty.name], capture_output=True, text=True)
        empty.cleanup()
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("no episode_", res.stderr)


if __name__ == "__main__":
    unittest.main()
