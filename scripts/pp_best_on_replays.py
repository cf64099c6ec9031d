#!/usr/bin/env python3
"""The proven best easy search, scored on the episodes of replays beside the learnt policy.

Usage: scripts/pp_best_on_replays.py REPLAY_DIR --plans results/pp_optimum/easy_classes.jsonl
                                     [--json]

PLANS is scripts/pp_optimum.py's output: one best joint search per class of predator start sets
under the grid's 8 symmetries. For each replay (`tarmac replay` of an easy Predator-Prey model),
the first symmetry (in a fixed order) that maps its start set onto a class's start is applied to
that class's plan, so the same plan serves every prey cell of a start set, as a policy that cannot
see the prey must. The plan is scored as `tarmac pp-plan` prices it (src/tarmac/eval/pp_plan.h):
steps(q) = min(t + max_i dist(p_i(t), q), max_steps), t the first step a predator is on the prey
cell q. Because every model evaluated with the same seed meets the same episodes, the difference
learnt - best is paired; it is printed as mean +- SE (sample sd / sqrt(n)) over the episodes.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pp_reference import Episode, manhattan  # noqa: E402
from replay_util import parse_replay_args  # noqa: E402


def symmetries(dim):
    """The 8 maps of the dim x dim grid onto itself, as functions of (row, col)."""
    out = []
    for transpose in (False, True):
        for flip_r in (False, True):
            for flip_c in (False, True):
                def g(p, t=transpose, fr=flip_r, fc=flip_c):
                    r, c = (p[1], p[0]) if t else p
                    return (dim - 1 - r if fr else r, dim - 1 - c if fc else c)
                out.append(g)
    return out


def load_plans(path):
    """{sorted start cells: plan row} of PLANS, exiting with a message on a bad file."""
    plans = {}
    try:
        with open(path) as f:
            for n, line in enumerate(f, 1):
                if line.strip():
                    row = json.loads(line)
                    plans[tuple(sorted(row["start"]))] = row
    except OSError as e:
        sys.exit(f"{path}: {e.strerror}")
    except (json.JSONDecodeError, KeyError) as e:
        sys.exit(f"{path}:{n}: not a pp_optimum.py row ({e})")
    if not plans:
        sys.exit(f"{path}: no plans")
    return plans


def best_steps(ep, plans):
    """(steps of the best plan of ep's start class on ep's prey cell, whether it is proven, the
    moves until a predator is on the prey: max_steps when none gets there)."""
    d = ep.dim
    for g in symmetries(d):
        key = tuple(sorted(g(p)[0] * d + g(p)[1] for p in ep.starts))
        row = plans.get(key)
        if row is None:
            continue
        if row.get("dim", d) != d or row.get("max_steps", ep.max_steps) != ep.max_steps:
            raise ValueError(f"plans are for dim {row.get('dim')} and max_steps "
                             f"{row.get('max_steps')}, the replays for {d} and {ep.max_steps}")
        plan = row["exact_plan"]
        q = g(ep.prey)
        for t, cells in enumerate(plan["cells"]):
            pos = [divmod(c, d) for c in cells]
            if q in pos:
                far = max(manhattan(p, q) for p in pos)
                return min(t + far, ep.max_steps), bool(plan["optimal"]), min(t, ep.max_steps)
        return ep.max_steps, bool(plan["optimal"]), ep.max_steps
    raise ValueError(f"no class of the plans holds the start {ep.starts}")


def compare(files, plans):
    """{episodes, proven, best, best_find, best_gather, learnt, excess, excess_se, learnt_faster,
    learnt_slower} over the replay files (means of steps taken, and of the best plan's moves
    before and after the first arrival on the prey; excess = learnt - best, paired)."""
    best, learnt, proven, find = [], [], 0, 0
    for path in files:
        with open(path) as f:
            ep = Episode([json.loads(line) for line in f])
        steps, ok, first = best_steps(ep, plans)
        best.append(steps)
        find += first
        learnt.append(ep.learnt_steps)
        proven += ok
    n = len(files)
    diff = [a - b for a, b in zip(learnt, best)]
    mean = sum(diff) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in diff) / (n - 1)) if n > 1 else float("nan")
    return {"episodes": n, "proven": proven, "best": sum(best) / n, "best_find": find / n,
            "best_gather": (sum(best) - find) / n, "learnt": sum(learnt) / n,
            "excess": mean, "excess_se": sd / math.sqrt(n),
            "learnt_faster": sum(x < 0 for x in diff) / n,
            "learnt_slower": sum(x > 0 for x in diff) / n}


def main():
    args, files = parse_replay_args(
        __doc__, options=[(("--plans",), {"required": True,
                                          "help": "scripts/pp_optimum.py's OUT.jsonl"})],
        json_flag=True)
    plans = load_plans(args.plans)
    try:
        out = compare(files, plans)
    except (ValueError, KeyError) as e:
        sys.exit(f"{args.replays}: {e}")
    if args.json:
        print(json.dumps(out))
        return
    print(f"{out['episodes']} episodes of {args.replays} "
          f"({out['proven']} with a proven best plan)")
    print(f"best search {out['best']:.4f} steps (find {out['best_find']:.4f}, gather "
          f"{out['best_gather']:.4f}), learnt {out['learnt']:.4f}; "
          f"learnt - best {out['excess']:.4f} +- {out['excess_se']:.4f} (SE); learnt faster on "
          f"{100 * out['learnt_faster']:.1f}% of episodes, slower on "
          f"{100 * out['learnt_slower']:.1f}%")


if __name__ == "__main__":
    main()
