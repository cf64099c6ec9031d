#!/usr/bin/env python3
"""Table 2 (SHAPES) in the paper's layout from the sweep's run directories.

Rows are methods, columns the three settings; each cell is our mean success +- standard error
over seeds 1-5 (n), beside the paper's number from experiments/paper_shapes.yaml. A seed's value
is its run's final_eval.json (1000 episodes, evaluation seed 1000003) where results/runs/shapes
has it; otherwise, for seeds 1-3, the value of the run of sessions 1-5 whose directory was lost
(results/shapes/lost_runs.json). The per-seed list marks those with *, so the table says how
much of it can be re-checked from files in the repository.
Usage: scripts/shapes_table.py [ROOT [LOST]]
       (defaults results/runs/shapes and results/shapes/lost_runs.json; paths from the repository root)
"""
import json
import os
import sys

from table_util import paper_numbers, summary

SETTINGS = [("s30_red", "30x30 find[red]"), ("s50_red", "50x50 find[red]"),
            ("s50_rrgb", "50x50 find[red,red,green,blue]")]
METHODS = [("none", "No communication"), ("mean", "No attention (mean)"), ("tarmac", "TarMAC")]
SEEDS = ["1", "2", "3", "4", "5"]


def seed_values(root, group, lost):
    """[(seed, success %, lost?)] for the seeds that have a value."""
    values = []
    for seed in SEEDS:
        path = os.path.join(root, group, "seed_" + seed, "final_eval.json")
        if os.path.exists(path):
            with open(path) as f:
                values.append((seed, 100 * json.load(f)["success_rate"], False))
        elif seed in lost.get(group, {}):
            values.append((seed, 100 * lost[group][seed], True))
    return values


def table(root, lost_file, paper_file="experiments/paper_shapes.yaml"):
    """The Markdown table and the per-seed list, as one string."""
    paper = paper_numbers(paper_file)
    with open(lost_file) as f:
        lost = json.load(f)["runs"]
    out = []
    out.append("Success % (all agents on their goals after the last step), mean ± SE over seeds:\n")
    out.append("| method | " + " | ".join("%s: ours | paper" % s[1] for s in SETTINGS) + " |")
    out.append("|---" * (1 + 2 * len(SETTINGS)) + "|")
    for key, label in METHODS:
        cells = []
        for setting, _ in SETTINGS:
            group = setting + "_" + key
            cells.append(summary([v for _, v, _ in seed_values(root, group, lost)], "%.1f"))
            cells.append("%g" % paper[group] if group in paper else "-")
        out.append("| %s | %s |" % (label, " | ".join(cells)))
    out.append("\nPer seed (*: run directory lost, value from %s):\n" % lost_file)
    for setting, name in SETTINGS:
        for key, _ in METHODS:
            values = seed_values(root, setting + "_" + key, lost)
            out.append("- %s, %s: " % (name, key) + ", ".join(
                "s%s %.1f%s" % (s, v, "*" if gone else "") for s, v, gone in values))
    return "\n".join(out)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "results/runs/shapes"
    lost_file = sys.argv[2] if len(sys.argv) > 2 else "results/shapes/lost_runs.json"
    print(table(root, lost_file))


if __name__ == "__main__":
    main()
