#!/usr/bin/env python3
"""scripts/pp_optimum.py with a stand-in for `tarmac pp-plan` (run by CTest): the weighting of
the classes by their start sets, the resumption, and the refusal of a corrupt results file."""
import json
import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "pp_optimum.py")

# Two classes: start [0] (3 start sets, 1.0 expected steps, proven) and start [2] (1 set, 3.0,
# not proven). Every planned start is logged to CALLS.
FAKE = textwrap.dedent("""\
    #!{python}
    import json, sys
    args = sys.argv[1:]
    if "--start" not in args:
        print(json.dumps({{"classes": [{{"start": [0], "count": 3}},
                                       {{"start": [2], "count": 1}}]}}))
        sys.exit(0)
    cell = int(args[args.index("--start") + 1])
    with open({calls!r}, "a") as f:
        f.write(f"{{cell}}\\n")
    print(json.dumps({{"start": [cell], "beam_plan": {{"expected_steps": cell + 2.0}},
                      "exact_plan": {{"expected_steps": cell + 1.0, "optimal": cell == 0}}}}))
""")


class PpOptimumTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.calls = os.path.join(self.dir.name, "calls.txt")
        self.fake = os.path.join(self.dir.name, "tarmac")
        with open(self.fake, "w") as f:
            f.write(FAKE.format(python=sys.executable, calls=self.calls))
        os.chmod(self.fake, 0o755)
        self.out = os.path.join(self.dir.name, "classes.jsonl")

    def tearDown(self):
        self.dir.cleanup()

    def run_script(self, *extra):
        return subprocess.run([sys.executable, SCRIPT, self.out, "--tarmac", self.fake, *extra],
                              capture_output=True, text=True)

    def calls_made(self):
        if not os.path.exists(self.calls):
            return []
        with open(self.calls) as f:
            return f.read().split()

    def test_weights_classes_by_their_start_sets(self):
        r = self.run_script()
        self.assertEqual(r.returncode, 0, r.stderr)
        s = json.loads(r.stdout)
        self.assertEqual(s["classes"], 2)
        self.assertEqual(s["start_sets"], 4)
        self.assertEqual(s["proven_start_sets"], 3)
        self.assertAlmostEqual(s["mean_expected_steps"], (3 * 1.0 + 1 * 3.0) / 4)
        self.assertEqual(self.calls_made(), ["0", "2"])

    def test_resumes_without_planning_a_class_twice(self):
        self.run_script()
        with open(self.out) as f:
            first = f.readline()
        with open(self.out, "w") as f:
            f.write(first)  # as if stopped after the first class
        r = self.run_script()
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.calls_made(), ["0", "2", "2"])
        self.assertEqual(json.loads(r.stdout)["classes"], 2)
        summary = self.run_script("--summary")
        self.assertEqual(summary.stdout, r.stdout)
        self.assertEqual(self.calls_made(), ["0", "2", "2"])

    def test_corrupt_line_is_named_and_kept(self):
        with open(self.out, "w") as f:
            f.write("{not json\n")
        r = self.run_script()
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("classes.jsonl:1", r.stderr)
        with open(self.out) as f:
            self.assertEqual(f.read(), "{not json\n")
        self.assertEqual(self.calls_made(), [])

    def test_missing_tarmac_is_named(self):
        r = subprocess.run([sys.executable, SCRIPT, self.out, "--tarmac",
                            os.path.join(self.dir.name, "no_such_tarmac")],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no_such_tarmac", r.stderr)
        self.assertNotIn("Traceback", r.stderr)


if __name__ == "__main__":
    unittest.main()
