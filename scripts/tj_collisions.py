#!/usr/bin/env python3
"""Where and why Traffic Junction cars collide, from a directory of replays.

Usage: scripts/tj_collisions.py REPLAY_DIR   (from `tarmac replay` of a Traffic Junction model)

A collision event is a cell holding two or more alive cars after a step. For each event it looks
at the cars' actions on the step that led there (0 gas, 1 brake, as in the replay's "actions")
and at the probability the policy gave the chosen action, and prints: the number of events, how
many had every car choosing gas, the share of events in which even the least confident car chose
its action with probability >= 0.99, and the cells with the most events.
"""
import collections
import glob
import json
import os
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    files = sorted(glob.glob(os.path.join(sys.argv[1], "episode_*.jsonl")))
    if not files:
        sys.exit(f"no episode_*.jsonl in {sys.argv[1]}")
    cells = collections.Counter()
    actions = collections.Counter()
    confident = events = 0
    for path in files:
        with open(path) as f:
            rows = [json.loads(line) for line in f]
        if rows[0].get("env", {}).get("name") != "traffic_junction":
            sys.exit(f"{path}: not a Traffic Junction replay")
        steps = {r["t"]: r for r in rows if "t" in r}
        for t, step in steps.items():
            if step.get("collisions", 0) == 0 or t - 1 not in steps:
                continue
            on_cell = collections.defaultdict(list)
            for i, agent in enumerate(step["agents"]):
                if agent["alive"]:
                    on_cell[tuple(agent["pos"])].append(i)
            before = steps[t - 1]["agents"]
            for cell, ids in on_cell.items():
                if len(ids) < 2:
                    continue
                chosen = [(before[i]["action"], before[i]["probs"][before[i]["action"]])
                          for i in ids if before[i].get("probs")]
                if len(chosen) < 2:
                    continue  # a car that entered on this step has no earlier action
                events += 1
                cells[cell] += 1
                actions[tuple(sorted(a for a, _ in chosen))] += 1
                confident += min(p for _, p in chosen) >= 0.99
    print(f"episodes {len(files)}  collision events {events}")
    for acts, n in actions.most_common():
        names = "+".join("gas" if a == 0 else "brake" for a in acts)
        print(f"  actions before ({names}): {n}")
    if events:
        print(f"  least confident car's chosen-action probability >= 0.99: "
              f"{confident / events:.1%}")
    print("  cells with most events (row, col): " +
          ", ".join(f"{c}: {n}" for c, n in cells.most_common(8)))


if __name__ == "__main__":
    main()
