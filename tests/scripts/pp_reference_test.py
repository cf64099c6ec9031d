#!/usr/bin/env python3
"""scripts/pp_reference.py on hand-built 3x3 and 5x5 replays (run by CTest).

Cells are (row, col). The walks below are worked out by hand in the comments: a searching
predator goes to its nearest unseen cell, ties to the lowest (row, col), moving rows first.
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "scripts", "pp_reference.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
import pp_reference  # noqa: E402


def rows(starts, prey, dim=3, vision=0, max_steps=20, learnt_steps=7.0, success=True,
         trail=(), final=None):
    """A replay whose step t >= 1 starts from the cells trail[t - 1] and whose last step ends on
    `final` (default: the last cells given)."""
    head = {"schema": "tarmac-replay", "max_steps": max_steps,
            "env": {"name": "predator_prey", "params": {}},
            "scene": {"dim": dim, "vision": vision, "predators": len(starts), "prey": list(prey),
                      "prey_comm": False}}
    cells = [starts, *trail]
    steps = [{"t": t, "agents": [{"pos": list(p)} for p in c]} for t, c in enumerate(cells)]
    footer = {"footer": True, "success": success, "steps": int(learnt_steps),
              "metrics": {"steps_taken": learnt_steps, "success": float(success)},
              "final_positions": [list(p) for p in (final or cells[-1])]}
    return [head, *steps, footer]


def episode(*args, **kwargs):
    return pp_reference.Episode(rows(*args, **kwargs))


class PredatorPreyReferenceTest(unittest.TestCase):
    def test_one_predator_sweeps_the_grid(self):
        # From (0,0): (0,1), (0,2), (1,2), (1,1), (1,0), (2,0), (2,1), then onto the prey at
        # (2,2): 8 moves. Without teammates, shared play is the same walk.
        ep = episode([(0, 0)], (2, 2))
        self.assertEqual(pp_reference.play(ep, False), (8, True))
        self.assertEqual(pp_reference.play(ep, True), (8, True))
        self.assertEqual(pp_reference.oracle(ep), (4, True))
        ep = episode([(0, 0)], (2, 2), max_steps=7)
        self.assertEqual(pp_reference.play(ep, False), (7, False))
        ep = episode([(0, 0)], (2, 2), max_steps=3)
        self.assertEqual(pp_reference.oracle(ep), (3, False))

    def test_messages_and_their_delay(self):
        # Prey at (2,0), predators A at (0,0) and B at (0,2).
        # Search: A walks (0,1), (0,2), (1,2), (1,1), (1,0), (2,0): on the prey after 6 moves.
        # B walks (0,1), (0,0), (1,0), (1,1), (1,2), (2,2), (2,1), (2,0): 8 moves.
        # Shared, one step late: A takes (0,1) and B, whose nearest (0,1) is taken, (1,2); then
        # A (1,1), B (2,2); A (1,0), B (2,1); A steps onto the prey at move 4 while B, its only
        # free unseen cell (1,0), moves up to (1,1). At move 5 B has not heard yet and heads for
        # (2,0), the one cell it does not know, to (2,1); at move 6 it knows and steps on: 6.
        # Same step: at move 4 B knows (2,1) is seen and (2,0) is the only unseen cell: 4.
        ep = episode([(0, 0), (0, 2)], (2, 0))
        self.assertEqual(pp_reference.play(ep, False), (8, True))
        self.assertEqual(pp_reference.play(ep, True), (6, True))
        self.assertEqual(pp_reference.play(ep, True, delay=0), (4, True))
        self.assertEqual(pp_reference.oracle(ep), (4, True))

    def test_phases_of_the_scripted_policies(self):
        # The episode above. Shared: A is on the prey after 4 moves with B on (1,1), 2 moves
        # away, which B then walks: find 4, gather 2, bound 2. Same step: both arrive at move 4.
        # Search: A arrives at move 6 with B on (2,2) (its walk above), 2 moves from the prey.
        # Oracle: A arrives after 2 moves, B then on (2,2) after moving down twice.
        ep = episode([(0, 0), (0, 2)], (2, 0))
        # Arrivals (A, B): shared 4 and 6, same step 4 and 4, search 6 and 8 (the walks of
        # test_messages_and_their_delay), oracle 2 and 4 (the distances).
        for (steps, _, first, arrivals), want, want_arrivals in [
                (pp_reference.play_traced(ep, True), (4, 2, 2), [4, 6]),
                (pp_reference.play_traced(ep, True, delay=0), (4, 0, 0), [4, 4]),
                (pp_reference.play_traced(ep, False), (6, 2, 2), [6, 8]),
                (pp_reference.oracle_traced(ep), (2, 2, 2), [2, 4])]:
            self.assertEqual(pp_reference.phases(ep, steps, first), want)
            self.assertEqual(arrivals, want_arrivals)
        # Nobody arrives in 3 moves: every step is the search, none is left to gather, and the
        # predator ends on (1,2) (the sweep of the first test), 1 move from the prey.
        ep = episode([(0, 0)], (2, 2), max_steps=3)
        steps, ok, first, arrivals = pp_reference.play_traced(ep, False)
        self.assertEqual((steps, ok, pp_reference.phases(ep, steps, first)), (3, False, (3, 0, 1)))
        self.assertEqual(arrivals, [3])

    def test_phases_of_the_learnt_policy(self):
        # A is on the prey (2,0) after 2 moves, B then on (0,0), 2 moves away; the episode ends
        # after 5: find 2, gather 3, one step more than the bound of 2.
        ep = episode([(0, 0), (0, 2)], (2, 0), learnt_steps=5.0,
                     trail=[[(1, 0), (0, 1)], [(2, 0), (0, 0)], [(2, 0), (1, 0)],
                            [(2, 0), (1, 1)]], final=[(2, 0), (2, 0)])
        self.assertEqual(ep.learnt_first, (2, [(2, 0), (0, 0)]))
        self.assertEqual(pp_reference.phases(ep, 5.0, ep.learnt_first), (2, 3.0, 2))
        self.assertEqual(ep.learnt_arrivals, [2, 5])
        # Everyone arrives on the last move, which has no step row of its own: the footer's cells.
        ep = episode([(1, 0)], (2, 0), learnt_steps=1.0, final=[(2, 0)])
        self.assertEqual(ep.learnt_first, (1, [(2, 0)]))

    def test_vision_one_sees_the_neighbours(self):
        # On 5x5 with vision 1 the prey at (1,1) is in view from (0,0): down, then right.
        ep = episode([(0, 0)], (1, 1), dim=5, vision=1)
        self.assertEqual(pp_reference.play(ep, False), (2, True))
        self.assertEqual(ep.window((0, 0)), {(0, 0), (0, 1), (1, 0), (1, 1)})

    def test_script_averages_episodes(self):
        with tempfile.TemporaryDirectory() as d:
            for k, r in enumerate([rows([(0, 0)], (2, 2), learnt_steps=9.0),
                                   rows([(0, 0), (0, 2)], (2, 0), learnt_steps=20.0,
                                        success=False)]):
                with open(os.path.join(d, f"episode_{k:04d}.jsonl"), "w") as f:
                    f.write("".join(json.dumps(x) + "\n" for x in r))
            out = subprocess.run([sys.executable, SCRIPT, d, "--json"], check=True,
                                 capture_output=True, text=True).stdout
        res = json.loads(out)
        self.assertEqual(res["episodes"], 2)
        self.assertEqual(res["learnt"], {"steps_taken": 14.5, "success": 0.5})
        self.assertEqual(res["search"], {"steps_taken": 8.0, "success": 1.0})
        self.assertEqual(res["shared"], {"steps_taken": 7.0, "success": 1.0})
        self.assertEqual(res["shared_same_step"], {"steps_taken": 6.0, "success": 1.0})
        self.assertEqual(res["oracle"], {"steps_taken": 4.0, "success": 1.0})
        # The learnt policy's phases of the episode of test_phases_of_the_learnt_policy, and of
        # the same start failed: B never reaches the prey, so its gather of 18 is cut by the
        # limit and left out of gather_excess, the mean over successful episodes. Arrivals: A
        # after 2 moves in both, B after 5 (the footer's cells, after the last move) and never
        # (counted as the 20 steps): (2 + 5) / 2 and (2 + 20) / 2, so 7.25. Shared play: 4 and 6.
        trail = [[(1, 0), (0, 1)], [(2, 0), (0, 0)]]
        with tempfile.TemporaryDirectory() as d:
            for k, r in enumerate([
                    rows([(0, 0), (0, 2)], (2, 0), learnt_steps=5.0, trail=trail,
                         final=[(2, 0), (2, 0)]),
                    rows([(0, 0), (0, 2)], (2, 0), learnt_steps=20.0, success=False,
                         trail=trail, final=[(2, 0), (0, 0)])]):
                with open(os.path.join(d, f"episode_{k:04d}.jsonl"), "w") as f:
                    f.write("".join(json.dumps(x) + "\n" for x in r))
            out = subprocess.run([sys.executable, SCRIPT, d, "--json", "--phases"], check=True,
                                 capture_output=True, text=True).stdout
        res = json.loads(out)
        self.assertEqual(res["learnt"], {"steps_taken": 12.5, "success": 0.5, "find": 2.0,
                                         "gather": 10.5, "gather_bound": 2.0,
                                         "gather_excess": 1.0, "arrival": 7.25})
        self.assertEqual(res["shared"], {"steps_taken": 6.0, "success": 1.0, "find": 4.0,
                                         "gather": 2.0, "gather_bound": 2.0,
                                         "gather_excess": 0.0, "arrival": 5.0})

    def test_gates_by_role(self):
        # Two predators and a prey slot over three step rows: predator A open at t = 0, 1, 2,
        # predator B open at t = 0 only and dead (left out) at t = 2, the prey open at t = 1 only.
        r = rows([(0, 0), (0, 2)], (2, 0), trail=[[(1, 0), (0, 1)], [(2, 0), (0, 0)]])
        opened = {0: (True, True, True), 1: (True, False, False), 2: (False, True, False)}
        for step in (x for x in r if "t" in x):
            t = step["t"]
            step["agents"].append({"pos": [2, 0], "goal": "prey"})
            for i, a in enumerate(step["agents"]):
                a["gate_open"] = opened[i][t]
                a["alive"] = not (i == 1 and t == 2)
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "episode_0000.jsonl"), "w") as f:
                f.write("".join(json.dumps(x) + "\n" for x in r))
            with open(os.path.join(d, "episode_0001.jsonl"), "w") as f:  # no gates recorded
                f.write("".join(json.dumps(x) + "\n" for x in rows([(0, 0)], (2, 2))))
            res = json.loads(subprocess.run([sys.executable, SCRIPT, d, "--json", "--gates"],
                                            check=True, capture_output=True, text=True).stdout)
            text = subprocess.run([sys.executable, SCRIPT, d, "--gates"], check=True,
                                  capture_output=True, text=True).stdout
        # Predators: 4 open of 5 living decisions; the prey: 1 of 3.
        self.assertEqual(res["learnt_gates_open"], {"predators": 0.8, "prey": 1 / 3})
        self.assertIn("gates open: predators 80.0%, prey 33.3%", text)
        ep = episode([(0, 0)], (2, 2))
        self.assertEqual(ep.gates, {"predators": [0, 0], "prey": [0, 0]})

    def test_rejects_other_replays(self):
        r = rows([(0, 0)], (2, 2))
        r[0]["env"]["name"] = "shapes"
        with self.assertRaises(ValueError):
            pp_reference.Episode(r)
        with self.assertRaises(ValueError):  # no footer: the replay was cut short
            pp_reference.Episode(rows([(0, 0)], (2, 2))[:2])


if __name__ == "__main__":
    unittest.main()
