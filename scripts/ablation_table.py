#!/usr/bin/env python3
"""Message ablation of trained checkpoints: `tarmac eval` with the messages as
trained, zeroed, and shuffled across environments (--ablate-messages), on the
same episodes. Prints a Markdown table of success rates, one row per checkpoint,
and writes the raw results as JSON lines to --json if given.

Usage: scripts/ablation_table.py [--episodes N] [--seed S] [--json FILE [--append]] CHECKPOINT...
       scripts/ablation_table.py --from-json FILE   (the table again, from saved results)
The binary is $TARMAC (default ./build/tarmac). Environments whose evaluation reports
steps_taken (Predator-Prey, houses) get the mean steps beside the success rate."""
import argparse
import json
import os
import subprocess
import sys

MODES = ("none", "zero", "shuffle")


def evaluate(tarmac, checkpoint, episodes, seed, mode):
    cmd = [tarmac, "eval", "--checkpoint", checkpoint, "--episodes", str(episodes),
           "--seed", str(seed), "--threads", "1", "--json", "--ablate-messages", mode]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"[ablation] {' '.join(cmd)} failed:\n{out.stderr}")
    return json.loads(out.stdout)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--episodes", type=int, default=1000)
    p.add_argument("--seed", type=int, default=1000003)
    p.add_argument("--json", help="also write every result here, one JSON object per line")
    p.add_argument("--append", action="store_true",
                   help="add to the --json file instead of replacing it")
    p.add_argument("--from-json", help="print the table of results saved with --json")
    p.add_argument("checkpoints", nargs="*")
    args = p.parse_args()
    if args.from_json:
        print_table(load(args.from_json))
        return
    if not args.checkpoints:
        p.error("give checkpoints or --from-json")
    tarmac = os.environ.get("TARMAC", "./build/tarmac")
    rows = []
    for ckpt in args.checkpoints:
        if not os.path.isfile(ckpt):
            sys.exit(f"[ablation] {ckpt}: no such file")
        res = {m: evaluate(tarmac, ckpt, args.episodes, args.seed, m) for m in MODES}
        rows.append((ckpt, res))
        print(f"[ablation] {ckpt}: " + ", ".join(
            f"{m} {res[m]['success_rate']:.3f}" for m in MODES), file=sys.stderr)
    if args.json:
        with open(args.json, "a" if args.append else "w") as f:
            for ckpt, res in rows:
                for m in MODES:
                    f.write(json.dumps({"checkpoint": ckpt, "ablation": m, "seed": args.seed,
                                        **res[m]}) + "\n")
    print_table([(c, r, args.seed) for c, r in rows])


def load(path):
    """Rows (checkpoint, {mode: result}, seed) of a file written with --json, in file order."""
    rows, index = [], {}
    with open(path) as f:
        for line in f:
            j = json.loads(line)
            if j["checkpoint"] not in index:
                index[j["checkpoint"]] = len(rows)
                rows.append((j["checkpoint"], {}, j.get("seed")))
            rows[index[j["checkpoint"]]][1][j["ablation"]] = j
    for ckpt, res, _ in rows:
        missing = [m for m in MODES if m not in res]
        if missing:
            sys.exit(f"[ablation] {path}: {ckpt} has no result for {', '.join(missing)}")
    return rows


def print_table(rows):
    episodes = {res["none"]["episodes"] for _, res, _ in rows}
    seeds = {seed for _, _, seed in rows}
    print(f"Success % (and mean steps where the environment reports them) over "
          f"{'/'.join(map(str, sorted(episodes)))} episodes of evaluation seed "
          f"{'/'.join(map(str, sorted(s for s in seeds if s is not None)))}.\n")
    print("| checkpoint | messages | zeroed | shuffled | zeroed - messages |")
    print("|---|---|---|---|---|")
    for ckpt, res, _ in rows:
        def cell(m):
            text = f"{100 * res[m]['success_rate']:.1f}"
            if "steps_taken" in res[m]:
                text += f" ({res[m]['steps_taken']:.2f} steps)"
            return text
        delta = 100 * (res["zero"]["success_rate"] - res["none"]["success_rate"])
        print(f"| `{ckpt}` | {cell('none')} | {cell('zero')} | {cell('shuffle')} | {delta:+.1f} |")


if __name__ == "__main__":
    main()
