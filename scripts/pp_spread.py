#!/usr/bin/env python3
"""How far apart the predators search, and how much of the grid they see, in Predator-Prey replays.

Usage: scripts/pp_spread.py REPLAY_DIR [--steps 0,5,10,20,30,40] [--json]   (from `tarmac replay`)

For each step t of `--steps`, over the episodes in which no predator has yet had the prey in its
window by step t (the search is still on):
- `searching`: how many episodes those are;
- `spread`: the mean over them of the predators' mean pairwise Manhattan distance at step t (cells);
- `coverage`: the mean fraction of the grid that has been in some predator's window up to step t.
Then, over all episodes, `never_seen`: the failed episodes in which no predator ever had the prey in
its window, beside all failed episodes. Step row t holds the cells after t moves, as in
scripts/pp_reference.py. Predators that flock stay close (a small `spread`) and see little that is
new (a `coverage` that stops growing).
"""
import json

import pp_reference
from replay_util import parse_replay_args


def mean_pairwise(cells):
    pairs = [(a, b) for i, a in enumerate(cells) for b in cells[i + 1:]]
    if not pairs:
        return 0.0
    return sum(abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in pairs) / len(pairs)


def load(path):
    """(the replay's pp_reference.Episode, its step rows, its footer); exits naming the file when
    it is not a complete Predator-Prey replay."""
    rows = [json.loads(line) for line in open(path)]
    try:
        ep = pp_reference.Episode(rows)
    except (ValueError, KeyError, StopIteration) as e:
        raise SystemExit(f"{path}: {e}")
    return ep, [r for r in rows if "t" in r], rows[-1]


def measure(paths, steps):
    """The summary of the docstring for the replay files `paths` at the steps `steps`: a dict
    with `episodes`, `failed`, `never_seen` and, per step, `searching`, `spread`, `coverage`
    (None where no episode is still searching)."""
    acc = {t: {"searching": 0, "spread": 0.0, "coverage": 0.0} for t in sorted(set(steps))}
    failed = never_seen = 0
    for path in paths:
        ep, rows, footer = load(path)
        n = len(ep.starts)
        seen = set()
        sighted = False
        for r in rows:
            cells = [tuple(a["pos"]) for a in r["agents"][:n]]
            windows = [ep.window(p) for p in cells]
            seen.update(*windows)
            sighted = sighted or any(ep.prey in w for w in windows)
            if not sighted and r["t"] in acc:
                a = acc[r["t"]]
                a["searching"] += 1
                a["spread"] += mean_pairwise(cells)
                a["coverage"] += len(seen) / (ep.dim * ep.dim)
        if not footer["success"]:
            failed += 1
            never_seen += not sighted
    table = {t: {"searching": a["searching"],
                 "spread": a["spread"] / a["searching"] if a["searching"] else None,
                 "coverage": a["coverage"] / a["searching"] if a["searching"] else None}
             for t, a in acc.items()}
    return {"episodes": len(paths), "failed": failed, "never_seen": never_seen, "steps": table}


def main():
    args, files = parse_replay_args(
        __doc__, [(("--steps",), {"default": "0,5,10,20,30,40",
                                  "help": "comma-separated steps at which to measure"})],
        json_flag=True)
    try:
        steps = [int(s) for s in args.steps.split(",")]
    except ValueError:
        raise SystemExit(f"--steps: not a comma-separated list of integers: {args.steps!r}")
    out = measure(files, steps)
    if args.json:
        print(json.dumps(out))
        return
    print(f"{out['episodes']} episodes, {out['failed']} failed, "
          f"{out['never_seen']} of them with the prey never seen")
    print("| step | searching | spread (cells) | coverage |")
    print("|---|---|---|---|")
    for t, a in out["steps"].items():
        if a["searching"]:
            print(f"| {t} | {a['searching']} | {a['spread']:.2f} | {a['coverage']:.3f} |")
        else:
            print(f"| {t} | 0 | - | - |")


if __name__ == "__main__":
    main()
