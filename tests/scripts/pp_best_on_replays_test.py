#!/usr/bin/env python3
"""scripts/pp_best_on_replays.py on hand-built 3x3 replays and plans (run by CTest).

Cells are (row, col), index row * 3 + col. The one plan is for the start class {0, 2}, the two
top corners: predator A walks (0,0) (0,1) (1,1), predator B (0,2) (1,2) (2,2); max_steps 6.
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "pp_best_on_replays.py")

PLAN = {"count": 4, "dim": 3, "max_steps": 6, "start": [0, 2],
        "exact_plan": {"expected_steps": 0.0, "optimal": True, "cells": [[0, 2], [1, 5], [4, 8]]}}


def write_replay(path, starts, prey, learnt_steps, dim=3, max_steps=6):
    """A Predator-Prey replay with vision 0 whose predators stay on `starts` and whose footer
    says the learnt policy took `learnt_steps`."""
    rows = [{"schema": "tarmac-replay", "max_steps": max_steps,
             "env": {"name": "predator_prey", "params": {}},
             "scene": {"dim": dim, "vision": 0, "predators": len(starts), "prey": list(prey),
                       "prey_comm": False}},
            {"t": 0, "agents": [{"pos": list(p)} for p in starts]},
            {"footer": True, "success": learnt_steps < max_steps,
             "final_positions": [list(p) for p in starts],
             "metrics": {"steps_taken": float(learnt_steps)}}]
    with open(path, "w") as f:
        for r in rows:
            f.write(json.dumps(r) + "\n")


class PpBestOnReplaysTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        d = self.dir.name
        self.replays = os.path.join(d, "replays")
        os.mkdir(self.replays)
        self.plans = os.path.join(d, "plans.jsonl")
        with open(self.plans, "w") as f:
            f.write(json.dumps(PLAN) + "\n")

    def tearDown(self):
        self.dir.cleanup()

    def run_script(self, plans=None):
        return subprocess.run([sys.executable, SCRIPT, self.replays, "--plans",
                               plans or self.plans, "--json"], capture_output=True, text=True)

    def test_scores_the_plan_under_the_first_symmetry_paired_with_learnt(self):
        # Episode 0 is the class's own start; prey (2,2) = cell 8, first covered by B after 2
        # moves, A then on (1,1), 2 cells away: 2 + 2 = 4 steps. Learnt 5: 1 more.
        write_replay(os.path.join(self.replays, "episode_0000.jsonl"), [(0, 0), (0, 2)],
                     (2, 2), 5)
        # Episode 1 starts in the bottom corners. The identity and the column flip do not map
        # them onto {0, 2}; the row flip (third in order) does, taking the prey (1,0) to (1,0),
        # which the plan never covers: max_steps, 6. (The row and column flip, fourth, would take
        # it to (1,2), covered by B after 1 move with A 2 cells away: 3.) Learnt 5: 1 fewer.
        write_replay(os.path.join(self.replays, "episode_0001.jsonl"), [(2, 0), (2, 2)],
                     (1, 0), 5)
        r = self.run_script()
        self.assertEqual(r.returncode, 0, r.stderr)
        out = json.loads(r.stdout)
        self.assertEqual((out["episodes"], out["proven"]), (2, 2))
        self.assertAlmostEqual(out["best"], (4 + 6) / 2)
        # Found after 2 moves, then 2 to gather; never found: 6 moves of search, none to gather.
        self.assertAlmostEqual(out["best_find"], (2 + 6) / 2)
        self.assertAlmostEqual(out["best_gather"], (2 + 0) / 2)
        self.assertAlmostEqual(out["learnt"], 5.0)
        # Differences +1 and -1: mean 0, sample sd sqrt(2), SE sqrt(2) / sqrt(2) = 1.
        self.assertAlmostEqual(out["excess"], 0.0)
        self.assertAlmostEqual(out["excess_se"], 1.0)
        self.assertAlmostEqual(out["learnt_faster"], 0.5)
        self.assertAlmostEqual(out["learnt_slower"], 0.5)

    def test_start_without_a_class_is_named(self):
        write_replay(os.path.join(self.replays, "episode_0000.jsonl"), [(0, 0), (1, 1)],
                     (2, 2), 5)
        r = self.run_script()
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no class of the plans holds the start [(0, 0), (1, 1)]", r.stderr)
        self.assertNotIn("Traceback", r.stderr)

    def test_plans_for_another_grid_are_refused(self):
        write_replay(os.path.join(self.replays, "episode_0000.jsonl"), [(0, 0), (0, 2)],
                     (2, 2), 5, max_steps=20)
        r = self.run_script()
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("max_steps 6, the replays for 3 and 20", r.stderr)

    def test_missing_or_corrupt_plans_are_named(self):
        write_replay(os.path.join(self.replays, "episode_0000.jsonl"), [(0, 0), (0, 2)],
                     (2, 2), 5)
        missing = os.path.join(self.dir.name, "no_such_plans.jsonl")
        r = self.run_script(missing)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no_such_plans.jsonl", r.stderr)
        with open(self.plans, "a") as f:
            f.write("{not json\n")
        r = self.run_script()
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("plans.jsonl:2", r.stderr)
        self.assertNotIn("Traceback", r.stderr)


if __name__ == "__main__":
    unittest.main()
