#!/usr/bin/env python3
"""Table 4 from the house sweep's run directories (results/runs/house/NAME/seed_S).

For each method: success rate, fraction of agents that arrived, mean steps over all episodes and
mean steps of the successful episodes, as mean +- standard error over seeds. The last is derived
exactly from final_eval.json: an episode ends before max_steps only when every agent has arrived
(success), so every failed episode lasts max_steps and
    steps of successful episodes = (steps_taken - (1 - success) * max_steps) / success.
The paper's "avg. # steps" (82.5 for TarMAC at 68.9% success) cannot include 500-step failures,
so it is compared with this column.
Usage: scripts/house_table.py [ROOT]   (default results/runs/house)
"""
import glob
import json
import math
import os
import sys

PAPER = {"none": (62.1, 186.5), "mean": (64.3, 101.3), "tarmac": (68.9, 82.5)}


def max_steps(run_dir):
    with open(os.path.join(run_dir, "config.yaml")) as f:
        section = None
        for line in f:
            if not line.startswith(" "):
                section = line.split(":")[0]
            elif section == "env" and line.strip().startswith("max_steps:"):
                return float(line.split(":")[1])
    raise SystemExit(run_dir + "/config.yaml: no env.max_steps")


def mean_se(values):
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return "-"
    m = sum(values) / len(values)
    if len(values) < 2:
        return "%.1f" % m
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))
    return "%.1f ± %.1f" % (m, sd / math.sqrt(len(values)))


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "results/runs/house"
    rows, notes = [], []
    for name in ("none", "mean", "tarmac"):
        runs = sorted(glob.glob(os.path.join(root, name, "seed_*")))
        runs = [r for r in runs if os.path.exists(os.path.join(r, "final_eval.json"))]
        if not runs:
            continue
        succ, arrived, steps, steps_succ, episodes, seeds = [], [], [], [], set(), []
        for r in runs:
            with open(os.path.join(r, "final_eval.json")) as f:
                ev = json.load(f)
            s, t, cap = ev["success_rate"], ev["steps_taken"], max_steps(r)
            succ.append(100 * s)
            arrived.append(100 * ev["arrived_frac"])
            steps.append(t)
            steps_succ.append((t - (1 - s) * cap) / s if s > 0 else float("nan"))
            episodes.add(ev["episodes"])
            seeds.append(os.path.basename(r)[len("seed_"):])
        paper = PAPER[name]
        rows.append("| %s | %s | %s | %s | %s | %s | %.1f | %.1f |" % (
            name, ",".join(seeds), mean_se(succ), mean_se(arrived), mean_se(steps),
            mean_se(steps_succ), paper[0], paper[1]))
        per_seed = ", ".join("s%s %.1f%% / %.0f" % (sd, a, b)
                             for sd, a, b in zip(seeds, succ, steps_succ))
        notes.append("- %s (success / steps of successful episodes): %s" % (name, per_seed))
        if len(episodes) != 1:
            raise SystemExit(name + ": runs evaluated on different episode counts")
    print("| method | seeds | success % | agents arrived % | steps (all episodes) |"
          " steps (successful episodes) | paper success % | paper steps |")
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    print("\nPer seed:")
    print("\n".join(notes))


if __name__ == "__main__":
    main()
