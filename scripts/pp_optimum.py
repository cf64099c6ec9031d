#!/usr/bin/env python3
"""The best joint search of easy Predator-Prey over every start, resumably.

Usage: scripts/pp_optimum.py OUT.jsonl [--tarmac build/tarmac] [--beam 30000]
                             [--exact 400000000] [--dim 5] [--predators 3]
       scripts/pp_optimum.py OUT.jsonl --summary

Runs `tarmac pp-plan --start CELLS --beam B --exact N --json` once per class of start sets under
the grid's symmetries (from `tarmac pp-plan --beam 1 --json`, which lists them with their
counts), appending one line per class to OUT.jsonl and skipping the classes already there, so a
stopped run resumes. The summary weights each class by its number of start sets, which the
reset draws equally often: it is the expected steps of the best search over the whole reset
distribution when every class is proven (`optimal`), and otherwise says how many are not.
"""
import argparse
import json
import os
import subprocess
import sys


def classes(tarmac, dim, predators):
    """[(cells, count)] of every start class, from the CLI."""
    cmd = [tarmac, "pp-plan", "--dim", str(dim), "--predators", str(predators), "--beam", "1",
           "--json"]
    try:
        out = subprocess.run(cmd, check=True, capture_output=True, text=True)
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit(f"{' '.join(cmd)} failed: {getattr(e, 'stderr', None) or e}")
    return [(c["start"], c["count"]) for c in json.loads(out.stdout)["classes"]]


def load(path):
    """{tuple(start): row} of the classes already planned in `path`."""
    done = {}
    if os.path.exists(path):
        with open(path) as f:
            for n, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    row = json.loads(line)
                except json.JSONDecodeError as e:
                    sys.exit(f"{path}:{n}: not JSON ({e}); remove the line to resume")
                done[tuple(row["start"])] = row
    return done


def summary(rows):
    """(mean expected steps weighted by count, start sets, start sets proven, classes)."""
    weight = sum(r["count"] for r in rows)
    mean = sum(r["count"] * r["exact_plan"]["expected_steps"] for r in rows) / weight
    proven = sum(r["count"] for r in rows if r["exact_plan"]["optimal"])
    return mean, weight, proven, len(rows)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out")
    p.add_argument("--tarmac", default="build/tarmac")
    p.add_argument("--beam", type=int, default=30000)
    p.add_argument("--exact", type=int, default=400000000)
    p.add_argument("--dim", type=int, default=5)
    p.add_argument("--predators", type=int, default=3)
    p.add_argument("--summary", action="store_true", help="only summarise OUT.jsonl")
    args = p.parse_args()
    done = load(args.out)
    if not args.summary:
        todo = [(c, n) for c, n in classes(args.tarmac, args.dim, args.predators)
                if tuple(c) not in done]
        for i, (cells, count) in enumerate(todo, 1):
            cmd = [args.tarmac, "pp-plan", "--dim", str(args.dim), "--predators",
                   str(args.predators), "--start", ",".join(map(str, cells)), "--beam",
                   str(args.beam), "--exact", str(args.exact), "--json"]
            try:
                out = subprocess.run(cmd, check=True, capture_output=True, text=True)
            except (OSError, subprocess.CalledProcessError) as e:
                detail = getattr(e, "stderr", None) or e
                sys.exit(f"{' '.join(cmd)} failed: {detail}\n{len(done)} classes kept in "
                         f"{args.out}; run again to resume")
            row = {"count": count, **json.loads(out.stdout)}
            with open(args.out, "a") as f:
                f.write(json.dumps(row) + "\n")
            done[tuple(cells)] = row
            print(f"[pp_optimum] {len(done)} classes planned ({i}/{len(todo)} this run), "
                  f"mean so far {summary(list(done.values()))[0]:.4f}", file=sys.stderr)
    if not done:
        sys.exit(f"{args.out}: no class planned yet")
    mean, weight, proven, n = summary(list(done.values()))
    print(json.dumps({"classes": n, "start_sets": weight, "proven_start_sets": proven,
                      "mean_expected_steps": mean}))


if __name__ == "__main__":
    main()
