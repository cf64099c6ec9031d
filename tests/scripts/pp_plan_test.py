#!/usr/bin/env python3
"""scripts/pp_plan.py on small grids whose best joint searches are worked out by hand (run by
CTest). Cells are (row, col); index r * dim + c."""
import itertools
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "pp_plan.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
sys.path.insert(0, HERE)
import pp_plan  # noqa: E402
from pp_reference_test import rows  # noqa: E402


def exhaustive(grid, starts, limit):
    """[(expected steps, expected mean arrival)] of every joint path of `limit` moves from
    `starts`, the prey uniform over the other cells: the first step at which a predator stands on
    the prey's cell, then every predator's walk to it, each arrival capped at `limit`."""
    cand = [q for q in range(len(grid.cells)) if q not in starts]
    out = []

    def walk(history):
        if len(history) == limit + 1:
            steps = arrival = 0
            for q in cand:
                t = next((t for t, cells in enumerate(history) if q in cells), None)
                arrivals = ([limit] * len(starts) if t is None else
                            [min(t + grid.dist[p][q], limit) for p in history[t]])
                steps += max(arrivals)
                arrival += sum(arrivals) / len(arrivals)
            out.append((steps / len(cand), arrival / len(cand)))
            return
        for moved in itertools.product(*(grid.next[p] for p in history[-1])):
            walk(history + [moved])

    walk([tuple(starts)])
    return out


class PredatorPreyPlanTest(unittest.TestCase):
    def test_one_predator_on_2x2(self):
        # From (0,0) the prey is on (0,1), (1,0) or (1,1). Best: (0,1) at step 1, (1,1) at 2, then
        # (1,0) at 3: (1 + 2 + 3) / 3 = 2. No plan covers two cells in one step, so none is better.
        grid = pp_plan.Grid(2)
        self.assertEqual(grid.next[0], [0, 1, 2])
        # With one predator its arrival is the episode's steps, whatever the objective.
        for objective in pp_plan.OBJECTIVES:
            self.assertEqual(pp_plan.plan(grid, [0], 10, 20, objective), (2.0, 2.0))
        # The step limit caps each episode: with 2 steps the third cell counts 2.
        got = pp_plan.plan(grid, [0], beam=10, max_steps=2)
        self.assertAlmostEqual(got[0], 5 / 3)
        self.assertAlmostEqual(got[1], 5 / 3)

    def test_the_gather_counts(self):
        # On 3x3 from (0,0) and (0,2), the prey uniform over the other 7 cells: the plan's
        # expectation is at least the oracle's, every predator walking straight to the prey.
        grid = pp_plan.Grid(3)
        starts = [0, 2]
        got = pp_plan.plan(grid, starts, beam=2000, max_steps=20)[0]
        oracle = sum(max(grid.dist[p][q] for p in starts) for q in range(9) if q not in starts) / 7
        self.assertGreaterEqual(got, oracle)
        # Here the wide beam does no worse than a beam of 1 (the plan of lowest bound each step).
        self.assertLessEqual(got, pp_plan.plan(grid, starts, beam=1, max_steps=20)[0])

    def test_two_predators_keep_together(self):
        # On 2x2 with predators on (0,0) and (1,1) the prey is on (0,1) or (1,0), diagonal to
        # each other. Best: both step onto (0,1) (1 step if the prey is there) and walk on
        # together to (1,0), reached at step 3: (1 + 3) / 2 = 2. Splitting up is worse: a cell
        # covered by one predator leaves the other at least 1 away (2 steps or more), and moving
        # onto both cells at once leaves each 2 from the other: 3 and 3.
        # Their mean arrival is 2 as well: (1 + 1) / 2 on (0,1), (3 + 3) / 2 on (1,0).
        grid = pp_plan.Grid(2)
        self.assertEqual(pp_plan.plan(grid, [0, 3], beam=100, max_steps=20), (2.0, 2.0))

    def test_matches_an_exhaustive_search(self):
        # Every joint path of 4 moves on 3x3, scored independently of the planner: the
        # wide beam finds the best (objective, then the other) for both objectives. From (0,0)
        # and (0,2) the objectives disagree: the least steps cost a later mean arrival.
        for starts in ([0, 2], [0, 8], [4, 0], [0, 5]):
            grid = pp_plan.Grid(3)
            scores = exhaustive(grid, starts, 4)
            for k, objective in enumerate(pp_plan.OBJECTIVES):
                want = min(scores, key=lambda s: (s[k], s[1 - k]))
                got = pp_plan.plan(grid, starts, 5000, 4, objective)
                self.assertAlmostEqual(got[0], want[0])
                self.assertAlmostEqual(got[1], want[1])
        scores = exhaustive(pp_plan.Grid(3), [0, 2], 4)
        by_steps = min(scores)
        by_arrival = min(scores, key=lambda s: (s[1], s[0]))
        self.assertLess(by_steps[0], by_arrival[0])
        self.assertLess(by_arrival[1], by_steps[1])

    def test_script_compares_with_the_greedy_search(self):
        # One predator on (0,0) of 2x2 (first test): the plan takes 2. The greedy search goes to
        # its nearest unseen cell, ties to the lowest index: (0,1), (1,1), (1,0): also 2. The
        # oracle walks straight: (1 + 1 + 2) / 3.
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "episode_0000.jsonl"), "w") as f:
                f.write("".join(json.dumps(x) + "\n" for x in rows([(0, 0)], (1, 1), dim=2)))
            out = subprocess.run([sys.executable, SCRIPT, d, "--json", "--beam", "10"],
                                 check=True, capture_output=True, text=True).stdout
        res = json.loads(out)
        self.assertEqual(res["episodes"], 1)
        self.assertEqual(res["objective"], "steps")
        self.assertEqual(res["plan"], {"steps": 2.0, "arrival": 2.0})
        self.assertEqual(res["shared_same_step"], {"steps": 2.0, "arrival": 2.0})
        self.assertAlmostEqual(res["oracle"]["steps"], 4 / 3)
        self.assertAlmostEqual(res["oracle"]["arrival"], 4 / 3)

    def test_rejects_vision(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "episode_0000.jsonl"), "w") as f:
                f.write("".join(json.dumps(x) + "\n"
                                for x in rows([(0, 0)], (2, 2), dim=5, vision=1)))
            res = subprocess.run([sys.executable, SCRIPT, d], capture_output=True, text=True)
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("only vision 0", res.stderr)


if __name__ == "__main__":
    unittest.main()
