#!/usr/bin/env python3
"""Mean training metric per window of updates, one row per run (results/predator_prey.md tables).

Reads each run's metrics.csv (one row per train.log_interval updates) and averages a column over
the rows whose update falls in (k*W, (k+1)*W], W the window. From --gates-from on, each cell also
gives the mean of gate_open in brackets (the gates are held open before train.gate_warmup, so the
column says nothing there). The last window holds only the rows that exist, and its heading says
which updates they are.
Usage: scripts/pp_windows.py [--window 600] [--column env_steps_taken] [--gates-from 3600]
                             [--label NAME] RUN_DIR [RUN_DIR ...]
"""
import argparse
import csv
import os
import sys


def read_rows(path):
    """The rows of a metrics.csv as dicts of floats; exits with a message naming a bad file."""
    if not os.path.exists(path):
        sys.exit("pp_windows: no metrics file %s" % path)
    with open(path) as f:
        try:
            return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
        except (TypeError, ValueError) as err:
            sys.exit("pp_windows: %s is not a numeric metrics.csv (%s)" % (path, err))


def windows(rows, window, column, gates_from):
    """[(first_update, last_update, mean_column, mean_gate_open or None)] for each window."""
    if rows and column not in rows[0]:
        sys.exit("pp_windows: no column '%s' (have: %s)" % (column, ", ".join(rows[0])))
    groups = {}
    for row in rows:
        update = int(row["update"])
        groups.setdefault((update - 1) // window, []).append(row)
    out = []
    for k in sorted(groups):
        group = groups[k]
        mean = sum(r[column] for r in group) / len(group)
        gate = None
        if gates_from is not None and k * window >= gates_from and "gate_open" in group[0]:
            gate = sum(r["gate_open"] for r in group) / len(group)
        out.append((int(group[0]["update"]), int(group[-1]["update"]), mean, gate))
    return out


def table(runs, window, column, gates_from):
    """A markdown table: the first run's windows as the heading, one row per (label, rows)."""
    per_run = [(label, windows(rows, window, column, gates_from)) for label, rows in runs]
    longest = max((w for _, w in per_run), key=len)
    head = ["%d-%d" % (first, last) for first, last, _, _ in longest]
    lines = ["| updates | " + " | ".join(head) + " |", "|---" * (1 + len(head)) + "|"]
    for label, wins in per_run:
        cells = []
        for _, _, mean, gate in wins:
            cells.append("%.2f" % mean + (" (%.0f%%)" % (100 * gate) if gate is not None else ""))
        cells += [""] * (len(head) - len(cells))
        lines.append("| %s | %s |" % (label, " | ".join(cells)))
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+", help="run directories (each with a metrics.csv)")
    parser.add_argument("--window", type=int, default=600, help="updates per window")
    parser.add_argument("--column", default="env_steps_taken", help="metrics.csv column")
    parser.add_argument("--gates-from", type=int, default=None,
                        help="show the mean gate_open from this update on")
    parser.add_argument("--label", action="append", default=[],
                        help="row label, once per run in order (default: the run directory)")
    args = parser.parse_args()
    if args.window <= 0:
        sys.exit("pp_windows: --window must be positive, got %d" % args.window)
    if args.label and len(args.label) != len(args.runs):
        sys.exit("pp_windows: %d labels for %d runs" % (len(args.label), len(args.runs)))
    labels = args.label or args.runs
    runs = [(label, read_rows(os.path.join(run, "metrics.csv")))
            for label, run in zip(labels, args.runs)]
    print(table(runs, args.window, args.column, args.gates_from))


if __name__ == "__main__":
    main()
