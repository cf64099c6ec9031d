#!/usr/bin/env python3
"""scripts/shapes_reference.py on hand-built 20x20 replays (run by CTest).

The image has four 10 px cells and one red block, rows 13-17 and columns 2-7 (cell 1,0). Moves
are 2 px, clamped to [0, 19]. The step counts below are worked out by hand in the comments.
"""
import json
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import shapes_reference  # noqa: E402


def image():
    return ["".join("f00000" if 13 <= r <= 17 and 2 <= c <= 7 else "000000" for c in range(20))
            for r in range(20)]


def episode(starts, max_steps, success=False):
    goals = ["red"] * len(starts)
    head = {"schema": "tarmac-replay", "max_steps": max_steps,
            "env": {"name": "shapes", "params": {"step_size": "2"}},
            "scene": {"size": 20, "cells": 2, "image": image(), "goals": goals,
                      "shapes": [{"cell": [1, 0], "color": "red", "kind": "square",
                                  "size": "big"}]}}
    step = {"t": 0, "agents": [{"pos": list(p), "goal": g} for p, g in zip(starts, goals)]}
    footer = {"footer": True, "success": success, "final_positions": [list(p) for p in starts]}
    return shapes_reference.Episode([head, step, footer])


def run(ep):
    mover = shapes_reference.Mover(ep.size, ep.step)
    return (shapes_reference.play(ep, mover, False), shapes_reference.play(ep, mover, True),
            shapes_reference.oracle(ep, mover))


class ShapesReferenceTest(unittest.TestCase):
    def test_clamped_moves_change_parity(self):
        d = shapes_reference.line_distances(20, 2)
        self.assertEqual(d[4][14], 5)
        self.assertEqual(d[4][5], 15)  # up to 18 (7 moves), clamped to 19 (1), down to 5 (7)
        self.assertEqual(d[18][19], 1)

    def test_one_agent(self):
        # Oracle: (4,4) -> (14,4), 5 moves. Search: cell (0,0) is seen from the start; cells
        # (0,1) and (1,0) are both 4 moves away and (0,1) comes first: 4 moves right to (4,12).
        # Then (1,1), 4 moves down to (12,12), empty. Then (1,0): 3 moves left to (12,6), where
        # red is in view, and 1 move down onto (14,6): 12 moves in all.
        for steps, search, oracle in [(4, False, False), (5, False, True), (11, False, True),
                                      (12, True, True)]:
            s, sh, o = run(episode([(4, 4)], steps))
            self.assertEqual((s, sh, o), ([search], [search], [oracle]), steps)

    def test_shared_view_helps(self):
        # Alone, agent 0 needs 12 moves (above) and agent 1, from (15,15), 11: up to (7,15),
        # left to (7,7), down to (11,7) where red is in view, onto (13,7). Together, agent 1
        # takes cell (1,0) because agent 0 took (0,1); it sees column 7 of the red block from
        # (15,9) after 3 moves and steps onto (15,7). Agent 0, at (4,10), moves to (6,10); then
        # agent 1's view from (15,7) shows columns 5-7, and (14,6) is 6 moves away: 10 in all.
        s, sh, o = run(episode([(4, 4), (15, 15)], 10))
        self.assertEqual(s, [False, False])
        self.assertEqual(sh, [True, True])
        self.assertEqual(o, [True, True])
        s, _, _ = run(episode([(4, 4), (15, 15)], 12))
        self.assertEqual(s, [True, True])

    def test_evaluate_counts_episodes_and_agents(self):
        with tempfile.TemporaryDirectory() as d:
            ep = episode([(4, 4), (15, 15)], 10)
            rows = [{"schema": "tarmac-replay", "max_steps": 10,
                     "env": {"name": "shapes", "params": {"step_size": "2"}},
                     "scene": {"size": 20, "cells": 2, "image": image(), "goals": ["red"] * 2,
                               "shapes": [{"cell": [1, 0], "color": "red", "kind": "square",
                                           "size": "big"}]}},
                    {"t": 0, "agents": [{"pos": list(p), "goal": "red"} for p in ep.starts]},
                    {"footer": True, "success": False, "final_positions": [[14, 4], [0, 0]]}]
            path = os.path.join(d, "episode_0000.jsonl")
            with open(path, "w") as f:
                f.write("".join(json.dumps(r) + "\n" for r in rows))
            res = shapes_reference.evaluate([path])
        self.assertEqual(res["learnt"], [0, 1, 2])
        self.assertEqual(res["search"], [0, 0, 2])
        self.assertEqual(res["shared"], [1, 2, 2])
        self.assertEqual(res["oracle"], [1, 2, 2])


if __name__ == "__main__":
    unittest.main()
