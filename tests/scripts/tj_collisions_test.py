#!/usr/bin/env python3
"""scripts/tj_collisions.py on a hand-built Traffic Junction replay (run by CTest)."""
import json
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import tj_collisions  # noqa: E402

GAS, BRAKE = 0, 1


def car(pos, action=GAS, p=0.995, alive=True):
    probs = [p, 1 - p] if action == GAS else [1 - p, p]
    return {"alive": alive, "pos": list(pos), "action": action, "probs": probs}


def write_replay(directory):
    # Step t's collisions are caused by its actions, so they show in the positions of step t + 1.
    steps = [
        # Cars 0 and 1 drive into (5, 5) from neighbouring cells: a new incident, in view.
        {"t": 0, "collisions": 1, "agents": [car((5, 4)), car((4, 5), p=0.9), car((-1, -1),
                                                                               alive=False)]},
        # They share (5, 5) and drive on together: the same pair again, not a new incident.
        {"t": 1, "collisions": 1, "agents": [car((5, 5)), car((5, 5)), car((-1, -1),
                                                                           alive=False)]},
        # Car 2 spawns onto (5, 6), where the pair now is.
        {"t": 2, "collisions": 1, "agents": [car((5, 6), BRAKE), car((5, 6), BRAKE),
                                             car((-1, -1), alive=False)]},
        {"t": 3, "collisions": 0, "agents": [car((5, 6), BRAKE), car((5, 6), BRAKE),
                                             car((5, 6))]},
    ]
    head = {"schema": "tarmac-replay", "env": {"name": "traffic_junction"}}
    path = os.path.join(directory, "episode_0000.jsonl")
    with open(path, "w") as f:
        for row in [head] + steps + [{"footer": True}]:
            f.write(json.dumps(row) + "\n")
    return path


class TjCollisionsTest(unittest.TestCase):
    def test_hand_built_episode(self):
        with tempfile.TemporaryDirectory() as d:
            res = tj_collisions.analyse([write_replay(d)], vision=1)
        self.assertEqual(res["failed"], 1)
        self.assertEqual(dict(res["kinds"]), {"new incident": 1,
                                              "pair already sharing a cell, driving on": 1,
                                              "spawn onto an occupied cell": 1})
        self.assertEqual(dict(res["cells"]), {(5, 5): 1})
        self.assertEqual(dict(res["actions"]), {(GAS, GAS): 1})
        self.assertEqual(res["confident"], 0)  # car 1 chose gas with probability 0.9
        self.assertEqual(res["in_view"], 1)

    def test_out_of_view_with_vision_zero(self):
        with tempfile.TemporaryDirectory() as d:
            res = tj_collisions.analyse([write_replay(d)], vision=0)
        self.assertEqual(res["in_view"], 0)


if __name__ == "__main__":
    unittest.main()
