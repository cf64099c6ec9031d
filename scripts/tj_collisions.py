#!/usr/bin/env python3
"""Where and why Traffic Junction cars collide, from a directory of replays.

Usage: scripts/tj_collisions.py [--vision V] REPLAY_DIR   (from `tarmac replay` of a Traffic Junction model)

A replay's step t holds the positions the cars acted on, their actions at t and the collisions
those actions caused (docs/replay_format.md), so the cells shared after step t are read from the
positions of step t + 1. A collision event is such a shared cell. It is a new incident when its
cars did not already share a cell at t (a pair that collided keeps sharing cells while it drives
on, and is counted again on each step), and a spawn when one of its cars entered the grid after
step t. For each new incident it prints the cars' actions at t and the probability the policy gave
them, and whether the cars were within each other's (2v+1)x(2v+1) view at t (vision v, 1 for
every preset): what a car could have known without messages. It also prints the cells with the
most new incidents and the number of episodes that failed.
"""
import collections
import json
import sys

from replay_util import parse_replay_args


def shared_cells(agents):
    """Cells holding two or more alive cars, as {cell: [slots]}."""
    on_cell = collections.defaultdict(list)
    for i, agent in enumerate(agents):
        if agent["alive"]:
            on_cell[tuple(agent["pos"])].append(i)
    return {c: ids for c, ids in on_cell.items() if len(ids) >= 2}


def analyse(files, vision):
    """Counts over the replay files: event kinds, incidents' actions and cells, and how many
    incidents were confident and within view."""
    kinds = collections.Counter()
    actions = collections.Counter()
    cells = collections.Counter()
    confident = in_view = incidents = failed = 0
    for path in files:
        with open(path) as f:
            rows = [json.loads(line) for line in f]
        if rows[0].get("env", {}).get("name") != "traffic_junction":
            sys.exit(f"{path}: not a Traffic Junction replay")
        steps = {r["t"]: r for r in rows if "t" in r}
        failed += any(s.get("collisions", 0) > 0 for s in steps.values())
        for t, step in sorted(steps.items()):
            if step.get("collisions", 0) == 0:
                continue
            if t + 1 not in steps:
                kinds["on the last step (positions after it not recorded)"] += 1
                continue
            now = step["agents"]
            shared_now = shared_cells(now)
            for cell, ids in shared_cells(steps[t + 1]["agents"]).items():
                if any(not now[i]["alive"] for i in ids):
                    kinds["spawn onto an occupied cell"] += 1
                    continue
                cells_now = {tuple(now[i]["pos"]) for i in ids}
                if len(cells_now) == 1 and next(iter(cells_now)) in shared_now:
                    kinds["pair already sharing a cell, driving on"] += 1
                    continue
                kinds["new incident"] += 1
                incidents += 1
                cells[cell] += 1
                chosen = [(now[i]["action"], now[i]["probs"][now[i]["action"]]) for i in ids]
                actions[tuple(sorted(a for a, _ in chosen))] += 1
                confident += min(q for _, q in chosen) >= 0.99
                pos = [now[i]["pos"] for i in ids]
                in_view += all(max(abs(a[0] - b[0]), abs(a[1] - b[1])) <= vision
                               for a in pos for b in pos)
    return {"episodes": len(files), "failed": failed, "kinds": kinds, "actions": actions,
            "cells": cells, "incidents": incidents, "confident": confident, "in_view": in_view}


def main():
    args, files = parse_replay_args(__doc__, [(["--vision"], dict(type=int, default=1))])
    res = analyse(files, args.vision)
    kinds, actions, cells = res["kinds"], res["actions"], res["cells"]
    incidents, confident, in_view = res["incidents"], res["confident"], res["in_view"]
    failed = res["failed"]
    print(f"episodes {len(files)}, failed {failed}; collision events {sum(kinds.values())}")
    for kind, n in kinds.most_common():
        print(f"  {kind}: {n}")
    for acts, n in actions.most_common():
        names = "+".join("gas" if a == 0 else "brake" for a in acts)
        print(f"  new incidents with actions ({names}): {n}")
    if incidents:
        print(f"  new incidents whose least confident car chose its action with probability "
              f">= 0.99: {confident / incidents:.1%}")
        print(f"  new incidents whose cars were all within each other's view at the step: "
              f"{in_view / incidents:.1%}")
    print("  cells with most new incidents (row, col): " +
          ", ".join(f"{c}: {n}" for c, n in cells.most_common(8)))


if __name__ == "__main__":
    main()
