#!/usr/bin/env python3
"""How targeted is a model's attention? Statistics of the attention rows in a directory of replays.

Usage: scripts/attention_stats.py REPLAY_DIR [--round R] [--json]   (from `tarmac replay`)

Each attention row is one receiver's weights over the alive senders at one step (paper eq. 2,
self included; docs/replay_format.md). For round R (default: the last) the script reports over
all rows with at least two senders: the mean entropy divided by that of uniform weights
(1 = every message averaged, as `mean` does; 0 = one sender only), the mean largest weight, the
mean weight on the receiver's own message, and the fraction of rows whose largest weight is
above 0.5.
"""
import json
import math
import sys

from replay_util import parse_replay_args


def row_stats(files, round_index=-1):
    """Sums over the rows of the replays: {rows, norm_entropy, max_weight, self_weight, peaked}."""
    out = {"rows": 0, "norm_entropy": 0.0, "max_weight": 0.0, "self_weight": 0.0, "peaked": 0}
    for path in files:
        with open(path) as f:
            for line in f:
                step = json.loads(line)
                rounds = step.get("attention")
                if "t" not in step or not rounds:
                    continue
                matrix = rounds[round_index]
                for a, row in enumerate(matrix):
                    senders = [w for w in row if w > 0]
                    k = len(senders)
                    if k < 2:
                        continue
                    out["rows"] += 1
                    out["norm_entropy"] += -sum(w * math.log(w) for w in senders) / math.log(k)
                    out["max_weight"] += max(row)
                    out["self_weight"] += row[a]
                    out["peaked"] += max(row) > 0.5
    return out


def main():
    args, files = parse_replay_args(__doc__, [(["--round"], dict(
        type=int, default=-1, help="communication round, from 0 (-1: last)"))], json_flag=True)
    s = row_stats(files, args.round)
    n = s["rows"]
    if n == 0:
        sys.exit(f"{args.replays}: no attention rows with two or more senders (a model without "
                 "attention, or single agents)")
    res = {"episodes": len(files), "rows": n, "norm_entropy": s["norm_entropy"] / n,
           "max_weight": s["max_weight"] / n, "self_weight": s["self_weight"] / n,
           "peaked_frac": s["peaked"] / n}
    if args.json:
        print(json.dumps(res))
        return
    print(f"{len(files)} episodes, {n} attention rows: entropy / uniform {res['norm_entropy']:.3f}, "
          f"largest weight {res['max_weight']:.3f}, own message {res['self_weight']:.3f}, "
          f"rows with a weight above 0.5: {100 * res['peaked_frac']:.1f}%")


if __name__ == "__main__":
    main()
