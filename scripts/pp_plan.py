#!/usr/bin/env python3
"""How few steps can Predator-Prey take with perfect messages? A planned joint search.

Usage: scripts/pp_plan.py REPLAY_DIR [--beam 1000] [--episodes 10] [--first 0]
                          [--objective steps|arrival] [--json]
       (from `tarmac replay` of a predator_prey model; only the episodes' starts are used)

Until a predator finds the prey, a predator's view says only "not here", which every predator
could foresee; so with perfect same-step messages the best policy before the prey is found is a
fixed joint path planned from the start cells, and after it every predator walks straight to the
prey. For a prey cell q first covered by the plan at step t, the episode takes
t + max_i dist(p_i(t), q) steps. With the prey uniform over the cells not under a predator at the
start (the environment's reset), a plan's expected steps are the mean of that over those cells.

The script searches the joint paths step by step, keeping the `--beam` plans of lowest cost so far
plus a lower bound on the rest (a cell still unseen at step t costs at least
t + max_i dist(p_i(t), q)), and prints, per episode start, the expected steps of the best plan it
found beside those of `pp_reference.py`'s greedy `shared_same_step` search (the same messages,
each predator taking the nearest unclaimed unseen cell) and the `oracle`, all as expectations
over the prey cell. The beam search finds a good plan, not a proven best one: each figure is the
expectation of a plan that exists, so it is an upper bound on the best achievable one. A wider
beam usually finds a better plan (measured: results/predator_prey.md), but beam search does not
promise it.
`--objective arrival` plans for the predators' mean arrival instead (the mean over predators
of the moves until each is on the prey): with IC3Net's mixed reward (0 on the prey) a predator's
return is -0.05 x its own arrival, so this is the plan the predators' summed returns favour. Each
plan is reported with both its expected steps and its expected mean arrival, beside the greedy
search's and the oracle's.
Vision 0 only (each predator sees its own cell), as the easy preset.
"""
import json
import sys

import pp_reference
from replay_util import parse_replay_args

MOVES = ((-1, 0), (0, 1), (1, 0), (0, -1), (0, 0))


OBJECTIVES = ("steps", "arrival")


class Grid:
    """Cell indices, moves and distances of a dim x dim grid."""

    def __init__(self, dim):
        self.dim = dim
        self.cells = [(r, c) for r in range(dim) for c in range(dim)]
        self.dist = [[pp_reference.manhattan(p, q) for q in self.cells] for p in self.cells]
        self.next = [sorted({(min(dim - 1, max(0, r + dr))) * dim + min(dim - 1, max(0, c + dc))
                             for dr, dc in MOVES}) for r, c in self.cells]
        self._dists = {}

    def dists(self, pos):
        """dists(pos)[q]: the distances from the predators on the cells `pos` to q."""
        if pos not in self._dists:
            self._dists[pos] = [tuple(self.dist[p][q] for p in pos)
                                for q in range(len(self.cells))]
        return self._dists[pos]


def costs(d, t, max_steps):
    """(steps, summed arrivals) of an episode whose prey is first covered after `t` moves, the
    predators then at the distances `d` from it and walking straight to it, each arrival capped
    at `max_steps`. Both are also lower bounds for a prey cell still unseen after `t` moves: a
    predator `d_i` away after `t` moves cannot arrive before `t + d_i`."""
    arrivals = [min(t + x, max_steps) for x in d]
    return max(arrivals), sum(arrivals)


def plan(grid, starts, beam, max_steps, objective="steps"):
    """(expected steps, expected mean arrival) of the best joint search found for `objective`
    (OBJECTIVES: the steps taken, or the predators' mean arrival, which IC3Net's mixed reward
    pays each predator for; ties go to the better of the other) with `beam` plans kept per step,
    the prey uniform over the cells not in `starts` (cell indices); an episode counts at most
    `max_steps`."""
    order = (0, 1) if objective == "steps" else (1, 0)
    npred = len(starts)
    cand = [q for q in range(len(grid.cells)) if q not in starts]
    unseen0 = sum(1 << q for q in cand)

    def cost(d, t):
        both = costs(d, t, max_steps)
        return both[order[0]], both[order[1]]

    def bound(pos, t, unseen):
        d = grid.dists(pos)
        out = [cost(d[q], t) for q in cand if unseen >> q & 1]
        return sum(o[0] for o in out), sum(o[1] for o in out)

    def plus(a, b):
        return a[0] + b[0], a[1] + b[1]

    # Past the limit every cell left costs every predator max_steps.
    left_cost = cost((max_steps,) * npred, 0)

    start = tuple(sorted(starts))
    # A plan: (lower bound, cost so far, cells, unseen cells as a bit set); costs are integer
    # pairs (objective, the other), compared in that order.
    frontier = [(bound(start, 0, unseen0), (0, 0), start, unseen0)]
    best = None
    t = 0
    while frontier:
        t += 1
        kept = {}
        for _, so_far, pos, unseen in frontier:
            for moved in _joint_moves(grid, pos):
                d = grid.dists(moved)
                hit = [q for q in set(moved) if unseen >> q & 1]
                c = so_far
                for q in hit:
                    c = plus(c, cost(d[q], t))
                left = unseen & ~sum(1 << q for q in hit)
                if not left or t >= max_steps:
                    k = bin(left).count("1")
                    done = plus(c, (k * left_cost[0], k * left_cost[1]))
                    best = done if best is None else min(best, done)
                    continue
                key = (moved, left)
                score = plus(c, bound(moved, t, left))
                if key not in kept or score < kept[key][0]:
                    kept[key] = (score, c, moved, left)
        frontier = sorted(kept.values())[:beam]
        if best is not None and (not frontier or frontier[0][0] >= best):
            break
    steps, summed = best if objective == "steps" else best[::-1]
    return steps / len(cand), summed / len(cand) / npred


def _joint_moves(grid, pos):
    """Every set of cells the predators on `pos` can stand on after one move (sorted tuples)."""
    out = {()}
    for p in pos:
        out = {o + (q,) for o in out for q in grid.next[p]}
    return {tuple(sorted(o)) for o in out}


def expected(ep, play):
    """(steps, mean arrival) of play(ep) (a `pp_reference` traced policy) averaged over every
    prey cell not under a predator at the start."""
    cells = [(r, c) for r in range(ep.dim) for c in range(ep.dim) if (r, c) not in ep.starts]
    prey, steps, arrival = ep.prey, 0, 0
    for q in cells:
        ep.prey = q
        out = play(ep)
        steps += out[0]
        arrival += sum(out[3]) / len(out[3])
    ep.prey = prey
    return steps / len(cells), arrival / len(cells)


POLICIES = ("plan", "shared_same_step", "oracle")


def evaluate(files, beam, objective="steps"):
    """[{policy: (expected steps, expected mean arrival)}] per replay's starts: the plan found
    for `objective`, the greedy shared_same_step search and the oracle."""
    out = []
    for path in files:
        with open(path) as f:
            ep = pp_reference.Episode([json.loads(line) for line in f])
        if ep.vision != 0:
            raise ValueError("only vision 0 is planned")
        grid = Grid(ep.dim)
        starts = [r * ep.dim + c for r, c in ep.starts]
        out.append({"plan": plan(grid, starts, beam, ep.max_steps, objective),
                    "shared_same_step": expected(
                        ep, lambda e: pp_reference.play_traced(e, True, delay=0)),
                    "oracle": expected(ep, pp_reference.oracle_traced)})
    return out


def main():
    args, files = parse_replay_args(__doc__, options=[
        (("--beam",), {"type": int, "default": 1000, "help": "plans kept per step"}),
        (("--episodes",), {"type": int, "default": 10, "help": "episode starts to plan"}),
        (("--first",), {"type": int, "default": 0, "help": "index of the first replay used"}),
        (("--objective",), {"choices": OBJECTIVES, "default": "steps",
                            "help": "what the plan minimises: the steps taken (the last "
                                    "arrival) or the predators' mean arrival"})],
        json_flag=True)
    files = files[args.first:args.first + args.episodes]
    try:
        rows = evaluate(files, args.beam, args.objective)
    except (ValueError, KeyError) as e:
        sys.exit(f"{args.replays}: {e}")
    n = len(rows)
    means = {k: [sum(r[k][i] for r in rows) / n for i in range(2)] for k in POLICIES}
    if args.json:
        print(json.dumps({"episodes": n, "beam": args.beam, "objective": args.objective,
                          **{k: {"steps": m[0], "arrival": m[1]} for k, m in means.items()},
                          "per_episode": rows}))
        return
    print(f"{n} episode starts of {args.replays}, beam {args.beam}, plan minimising "
          f"{args.objective}; expectations over the prey cell")
    print("| policy | expected steps taken | expected mean arrival |")
    print("|---|---|---|")
    for name, m in means.items():
        print(f"| {name} | {m[0]:.3f} | {m[1]:.3f} |")


if __name__ == "__main__":
    main()
