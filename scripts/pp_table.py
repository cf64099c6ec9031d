#!/usr/bin/env python3
"""Table 5 (Predator-Prey) in the paper's layout from the sweep's run directories.

Rows are methods, columns the three settings; each cell is our mean steps taken +- standard
error over the finished seeds (n), beside the paper's number from experiments/paper_pp.yaml.
A second table gives the success rate and the fraction of open gates of the same evaluations.
Every value comes from a run's final_eval.json (1000 episodes, evaluation seed 1000003).
Usage: scripts/pp_table.py [ROOT]   (default results/runs/pp)
"""
import glob
import json
import os
import sys

from table_util import paper_numbers, summary

SETTINGS = [("easy", "3 agents 5x5 v0 20 steps"), ("medium", "5 agents 10x10 v1 40 steps"),
            ("hard", "10 agents 20x20 v1 80 steps")]
METHODS = [("commnet", "CommNet"), ("ic3net", "IC3Net"), ("ic3net_tarmac", "IC3Net + TarMAC"),
           ("ic3net_tarmac2", "IC3Net + TarMAC 2-round")]


def evaluations(root, group):
    evals = []
    for run in sorted(glob.glob(os.path.join(root, group, "seed_*"))):
        path = os.path.join(run, "final_eval.json")
        if os.path.exists(path):
            with open(path) as f:
                evals.append(json.load(f))
    return evals


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "results/runs/pp"
    paper = paper_numbers("experiments/paper_pp.yaml")
    head = "| method | " + " | ".join("%s: ours | paper" % s[1] for s in SETTINGS) + " |"
    print("Steps taken (lower is better), mean ± SE over seeds:\n")
    print(head)
    print("|---" * (1 + 2 * len(SETTINGS)) + "|")
    for key, label in METHODS:
        cells = []
        for setting, _ in SETTINGS:
            group = setting + "_" + key
            cells.append(summary([e["steps_taken"] for e in evaluations(root, group)], "%.2f"))
            cells.append("%g" % paper[group] if group in paper else "-")
        print("| %s | %s |" % (label, " | ".join(cells)))
    print("\nSuccess % (every predator on the prey) / gates open %, same evaluations:\n")
    print("| method | " + " | ".join(s[1] for s in SETTINGS) + " |")
    print("|---" * (1 + len(SETTINGS)) + "|")
    for key, label in METHODS:
        cells = []
        for setting, _ in SETTINGS:
            evals = evaluations(root, setting + "_" + key)
            cell = summary([100 * e["success_rate"] for e in evals], "%.1f")
            if evals and "gate_open" in evals[0]:
                cell += " / " + summary([100 * e["gate_open"] for e in evals], "%.1f")
            cells.append(cell)
        print("| %s | %s |" % (label, " | ".join(cells)))


if __name__ == "__main__":
    main()
