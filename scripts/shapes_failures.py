#!/usr/bin/env python3
"""Why SHAPES agents miss their goals, from a directory of replays.

Usage: scripts/shapes_failures.py REPLAY_DIR   (from `tarmac replay` of a SHAPES model)

Shapes are centred in their cells and never leave them, so a pixel of the replay's image that is
not black belongs to the shape of its cell, and the scene's shape list says whether that shape
matches an agent's goal. For every agent the script follows its positions (those of each step and
the final one) and asks: is it on its goal after the last step; did a goal pixel ever lie in its
5x5 patch (what it could see without messages); was it ever on its goal, and did it leave it. It
prints the split of the agents that failed, the failure rate by number of goal shapes in the
image, and the cells where the failing agents ended.
"""
import collections
import json
import sys

from replay_util import parse_replay_args

COLOURS = {"red", "green", "blue"}
KINDS = {"circle", "square", "triangle"}
SIZES = {"small", "big"}


def parse_goal(text):
    """A goal string ('red', 'blue square') as {attribute: value}."""
    goal = {}
    for word in text.split():
        for attr, words in (("color", COLOURS), ("kind", KINDS), ("size", SIZES)):
            if word in words:
                goal[attr] = word
                break
        else:
            sys.exit(f"goal '{text}': unknown word '{word}'")
    return goal


class Scene:
    """The image of one episode and which pixels belong to which goal."""

    def __init__(self, scene):
        self.size = scene["size"]
        self.cell = self.size // scene["cells"]
        self.lit = [[row[6 * c:6 * c + 6] != "000000" for c in range(self.size)]
                    for row in scene["image"]]
        self.shapes = {tuple(s["cell"]): s for s in scene["shapes"]}

    def on(self, goal, r, c):
        """Whether pixel (r, c) is covered by a shape with all of the goal's attributes."""
        if not (0 <= r < self.size and 0 <= c < self.size) or not self.lit[r][c]:
            return False
        shape = self.shapes.get((r // self.cell, c // self.cell))
        return shape is not None and all(shape[k] == v for k, v in goal.items())

    def sees(self, goal, r, c, half=2):
        """Whether a goal pixel lies in the (2 half + 1)^2 patch centred on (r, c)."""
        return any(self.on(goal, r + dr, c + dc)
                   for dr in range(-half, half + 1) for dc in range(-half, half + 1))

    def goal_shapes(self, goal):
        return sum(all(s[k] == v for k, v in goal.items()) for s in self.shapes.values())


def analyse(files):
    """Counts over the replay files: failure kinds, failures by goal-shape count, end cells."""
    out = {"episodes": len(files), "episodes_failed": 0, "kinds": collections.Counter(),
           "by_count": collections.defaultdict(lambda: [0, 0]),  # goal shapes -> [agents, failed]
           "end_cells": collections.Counter(), "stays": 0, "leaves": 0, "cells": 0}
    for path in files:
        with open(path) as f:
            rows = [json.loads(line) for line in f]
        head = rows[0]
        if head.get("env", {}).get("name") != "shapes":
            sys.exit(f"{path}: not a SHAPES replay")
        scene = Scene(head["scene"])
        out["cells"] = head["scene"]["cells"]
        steps = [r for r in rows if "t" in r]
        footer = rows[-1]
        out["episodes_failed"] += not footer["success"]
        for a, final in enumerate(footer["final_positions"]):
            goal = parse_goal(steps[0]["agents"][a]["goal"])
            path_a = [tuple(s["agents"][a]["pos"]) for s in steps] + [tuple(final)]
            on = [scene.on(goal, r, c) for r, c in path_a]
            for now, nxt in zip(on, on[1:]):
                if now:
                    out["stays"] += nxt
                    out["leaves"] += not nxt
            count = out["by_count"][scene.goal_shapes(goal)]
            count[0] += 1
            if on[-1]:
                continue
            count[1] += 1
            out["end_cells"][(final[0] // scene.cell, final[1] // scene.cell)] += 1
            if any(on):
                out["kinds"]["was on its goal and left it"] += 1
            elif any(scene.sees(goal, r, c) for r, c in path_a):
                out["kinds"]["saw a goal pixel, never reached one"] += 1
            else:
                out["kinds"]["never saw a goal pixel"] += 1
    return out


def main():
    args, files = parse_replay_args(__doc__)
    res = analyse(files)
    by_count = res["by_count"]
    agents = sum(v[0] for v in by_count.values())
    failed = sum(v[1] for v in by_count.values())
    print(f"{res['episodes']} episodes, {res['episodes_failed']} failed; {agents} agents, "
          f"{failed} not on their goal after the last step ({100 * failed / agents:.1f}%)")
    for kind, n in res["kinds"].most_common():
        print(f"  {n:5d}  {100 * n / max(failed, 1):5.1f}%  {kind}")
    stays, leaves = res["stays"], res["leaves"]
    print(f"per step on a goal: stayed {stays}, left {leaves} "
          f"({100 * leaves / max(stays + leaves, 1):.1f}% left)")
    print("agents failing, by goal shapes in the image:")
    for n in sorted(by_count):
        total, bad = by_count[n]
        print(f"  {n} goal shape(s): {bad}/{total} ({100 * bad / total:.1f}%)")
    print("cells where the failing agents ended (row by row):")
    for r in range(res["cells"]):
        print("  " + " ".join(f"{res['end_cells'][(r, c)]:4d}" for c in range(res["cells"])))


if __name__ == "__main__":
    main()
