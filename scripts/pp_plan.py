#!/usr/bin/env python3
"""How few steps can Predator-Prey take with perfect messages? A planned joint search.

Usage: scripts/pp_plan.py REPLAY_DIR [--beam 1000] [--episodes 10] [--first 0] [--json]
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
Vision 0 only (each predator sees its own cell), as the easy preset.
"""
import json
import sys

import pp_reference
from replay_util import parse_replay_args

MOVES = ((-1, 0), (0, 1), (1, 0), (0, -1), (0, 0))


class Grid:
    """Cell indices, moves and distances of a dim x dim grid."""

    def __init__(self, dim):
        self.dim = dim
        self.cells = [(r, c) for r in range(dim) for c in range(dim)]
        self.dist = [[pp_reference.manhattan(p, q) for q in self.cells] for p in self.cells]
        self.next = [sorted({(min(dim - 1, max(0, r + dr))) * dim + min(dim - 1, max(0, c + dc))
                             for dr, dc in MOVES}) for r, c in self.cells]
        self._far = {}

    def far(self, pos):
        """far(pos)[q]: the largest distance from a predator on the cells `pos` to q."""
        if pos not in self._far:
            self._far[pos] = [max(self.dist[p][q] for p in pos) for q in range(len(self.cells))]
        return self._far[pos]


def plan(grid, starts, beam, max_steps):
    """Expected steps of the best joint search found with `beam` plans kept per step, the prey
    uniform over the cells not in `starts` (cell indices); an episode counts at most `max_steps`."""
    cand = [q for q in range(len(grid.cells)) if q not in starts]
    unseen0 = sum(1 << q for q in cand)

    def bound(pos, t, unseen):
        far = grid.far(pos)
        return sum(min(t + far[q], max_steps) for q in cand if unseen >> q & 1)

    start = tuple(sorted(starts))
    frontier = [(bound(start, 0, unseen0), 0, start, unseen0)]
    best = None
    t = 0
    while frontier:
        t += 1
        kept = {}
        for _, cost, pos, unseen in frontier:
            for moved in _joint_moves(grid, pos):
                far = grid.far(moved)
                hit = [q for q in set(moved) if unseen >> q & 1]
                c = cost + sum(min(t + far[q], max_steps) for q in hit)
                left = unseen & ~sum(1 << q for q in hit)
                if not left or t >= max_steps:  # past the limit every cell left costs max_steps
                    c += max_steps * bin(left).count("1")
                    best = c if best is None else min(best, c)
                    continue
                key = (moved, left)
                score = c + bound(moved, t, left)
                if key not in kept or score < kept[key][0]:
                    kept[key] = (score, c, moved, left)
        frontier = sorted(kept.values())[:beam]
        if best is not None and (not frontier or frontier[0][0] >= best):
            break
    return best / len(cand)


def _joint_moves(grid, pos):
    """Every set of cells the predators on `pos` can stand on after one move (sorted tuples)."""
    out = {()}
    for p in pos:
        out = {o + (q,) for o in out for q in grid.next[p]}
    return {tuple(sorted(o)) for o in out}


def expected(ep, play):
    """Mean of play(ep) (steps taken) over every prey cell not under a predator at the start."""
    cells = [(r, c) for r in range(ep.dim) for c in range(ep.dim) if (r, c) not in ep.starts]
    prey, total = ep.prey, 0
    for q in cells:
        ep.prey = q
        total += play(ep)[0]
    ep.prey = prey
    return total / len(cells)


def evaluate(files, beam):
    """[(plan, greedy shared_same_step, oracle)] expected steps per replay's starts."""
    out = []
    for path in files:
        with open(path) as f:
            ep = pp_reference.Episode([json.loads(line) for line in f])
        if ep.vision != 0:
            raise ValueError("only vision 0 is planned")
        grid = Grid(ep.dim)
        starts = [r * ep.dim + c for r, c in ep.starts]
        out.append((plan(grid, starts, beam, ep.max_steps),
                    expected(ep, lambda e: pp_reference.play(e, True, delay=0)),
                    expected(ep, pp_reference.oracle)))
    return out


def main():
    args, files = parse_replay_args(__doc__, options=[
        (("--beam",), {"type": int, "default": 1000, "help": "plans kept per step"}),
        (("--episodes",), {"type": int, "default": 10, "help": "episode starts to plan"}),
        (("--first",), {"type": int, "default": 0, "help": "index of the first replay used"})],
        json_flag=True)
    files = files[args.first:args.first + args.episodes]
    try:
        rows = evaluate(files, args.beam)
    except (ValueError, KeyError) as e:
        sys.exit(f"{args.replays}: {e}")
    n = len(rows)
    means = [sum(r[k] for r in rows) / n for k in range(3)]
    if args.json:
        print(json.dumps({"episodes": n, "beam": args.beam, "plan": means[0],
                          "shared_same_step": means[1], "oracle": means[2],
                          "per_episode": [list(r) for r in rows]}))
        return
    print(f"{n} episode starts of {args.replays}, beam {args.beam}; expected steps over the prey cell")
    print("| policy | expected steps taken |")
    print("|---|---|")
    for name, v in zip(("plan", "shared_same_step", "oracle"), means):
        print(f"| {name} | {v:.3f} |")


if __name__ == "__main__":
    main()
