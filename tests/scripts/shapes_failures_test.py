#!/usr/bin/env python3
"""scripts/shapes_failures.py on a hand-built 20x20 replay (run by CTest)."""
import json
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import shapes_failures  # noqa: E402


def image():
    """A red block on rows/cols 2-7 (cell 0,0) and a blue block on rows/cols 13-17 (cell 1,1)."""
    rows = []
    for r in range(20):
        row = ""
        for c in range(20):
            if 2 <= r <= 7 and 2 <= c <= 7:
                row += "f00000"
            elif 13 <= r <= 17 and 13 <= c <= 17:
                row += "0000e0"
            else:
                row += "000000"
        rows.append(row)
    return rows


def write_replay(directory):
    goals = ["red", "red", "red", "blue"]
    # Per agent: positions at steps 0 and 1, then the final position.
    paths = [[(0, 5), (2, 5), (5, 5)],       # reaches red and stays
             [(15, 3), (17, 3), (17, 3)],    # never within 2 px of red
             [(4, 4), (4, 6), (4, 10)],      # on red twice, then leaves
             [(10, 11), (11, 11), (11, 11)]]  # sees blue at (13, 13), never reaches it
    head = {"schema": "tarmac-replay", "env": {"name": "shapes"},
            "scene": {"size": 20, "cells": 2, "image": image(), "goals": goals,
                      "shapes": [{"cell": [0, 0], "color": "red", "kind": "square", "size": "big"},
                                 {"cell": [1, 1], "color": "blue", "kind": "circle",
                                  "size": "small"}]}}
    steps = [{"t": t, "agents": [{"pos": list(paths[a][t]), "goal": goals[a]} for a in range(4)]}
             for t in range(2)]
    footer = {"footer": True, "success": False,
              "final_positions": [list(p[2]) for p in paths]}
    path = os.path.join(directory, "episode_0000.jsonl")
    with open(path, "w") as f:
        for row in [head] + steps + [footer]:
            f.write(json.dumps(row) + "\n")
    return path


class ShapesFailuresTest(unittest.TestCase):
    def test_hand_built_episode(self):
        with tempfile.TemporaryDirectory() as d:
            res = shapes_failures.analyse([write_replay(d)])
        self.assertEqual(res["episodes_failed"], 1)
        self.assertEqual(dict(res["kinds"]), {"never saw a goal pixel": 1,
                                              "was on its goal and left it": 1,
                                              "saw a goal pixel, never reached one": 1})
        self.assertEqual((res["stays"], res["leaves"]), (2, 1))
        self.assertEqual(dict(res["by_count"]), {1: [4, 3]})
        self.assertEqual(dict(res["end_cells"]), {(1, 0): 1, (0, 1): 1, (1, 1): 1})

    def test_goal_attributes_must_all_match(self):
        scene = shapes_failures.Scene({"size": 20, "cells": 2, "image": image(),
                                       "shapes": [{"cell": [0, 0], "color": "red",
                                                   "kind": "square", "size": "big"}]})
        self.assertTrue(scene.on({"color": "red", "kind": "square"}, 3, 3))
        self.assertFalse(scene.on({"color": "red", "kind": "circle"}, 3, 3))
        self.assertFalse(scene.on({"color": "red"}, 1, 1))   # black pixel of the red cell
        self.assertFalse(scene.on({"color": "red"}, -1, 3))  # outside the image
        self.assertEqual(shapes_failures.parse_goal("small green circle"),
                         {"size": "small", "color": "green", "kind": "circle"})


if __name__ == "__main__":
    unittest.main()
