#!/usr/bin/env python3
"""Hand-written reference policies for Predator-Prey, on the episodes of a directory of replays.

Usage: scripts/pp_reference.py REPLAY_DIR [--json]   (from `tarmac replay` of a predator_prey model)

How few steps can a policy take in these episodes? The script plays three scripted policies from
each replay's prey cell and predator starts, with the environment's rules (moves of one cell,
clamped at the border; a predator on the prey stays there; the episode ends when every predator
is on the prey, or after max steps) and scores them as the environment does (`steps_taken`):
- `search`: no communication. A predator sees its (2v+1)^2 window. Until the prey has been in
  its window it walks to the nearest cell it has not seen; then it walks to the prey.
- `shared`: `search` with perfect, free communication, as fast as the models' messages: a
  predator knows what every other predator saw up to the step before (a message of step t is
  read at t + 1), and predators still searching split the unseen cells (each takes the nearest one
  that no predator before it took this step).
- `shared_same_step`: `shared` without the delay: a predator knows what the others see at the
  same step (as if messages were read before acting, like the second round of IC3Net's code).
- `oracle`: every predator knows the prey's cell from the start and walks straight to it (the
  largest Manhattan distance). No policy can do better.
Walking to a cell moves along the rows first, then along the columns; ties between cells go to
the lowest index (row-major). The learnt policy's figures are the replays' own (`learnt`).
"""
import json
import sys

from replay_util import parse_replay_args

NEVER = 10 ** 9
POLICIES = ("learnt", "search", "shared", "shared_same_step", "oracle")


class Episode:
    """One replay's grid, vision, prey cell, predator starts and step limit."""

    def __init__(self, rows):
        head = rows[0]
        if head.get("env", {}).get("name") != "predator_prey":
            raise ValueError("not a Predator-Prey replay")
        scene = head["scene"]
        self.dim = int(scene["dim"])
        self.vision = int(scene["vision"])
        self.prey = tuple(scene["prey"])
        self.max_steps = int(head["max_steps"])
        first = next(r for r in rows if "t" in r)
        self.starts = [tuple(a["pos"]) for a in first["agents"][:int(scene["predators"])]]
        footer = rows[-1]
        if not footer.get("footer"):
            raise ValueError("replay has no footer (cut short?)")
        self.learnt_steps = float(footer["metrics"]["steps_taken"])
        self.learnt_success = bool(footer["success"])

    def window(self, p):
        v = self.vision
        return {(r, c) for r in range(max(0, p[0] - v), min(self.dim, p[0] + v + 1))
                for c in range(max(0, p[1] - v), min(self.dim, p[1] + v + 1))}


def manhattan(p, q):
    return abs(p[0] - q[0]) + abs(p[1] - q[1])


def toward(p, q):
    """One move from p toward q: rows first, then columns."""
    if p[0] != q[0]:
        return (p[0] + (1 if q[0] > p[0] else -1), p[1])
    if p[1] != q[1]:
        return (p[0], p[1] + (1 if q[1] > p[1] else -1))
    return p


def play(ep, shared, delay=1):
    """Plays `search` (shared=False) or `shared`, where a predator learns what another saw
    `delay` steps later; returns (steps taken, success)."""
    n = len(ep.starts)
    pos = list(ep.starts)
    on_prey = [False] * n
    cells = [(r, c) for r in range(ep.dim) for c in range(ep.dim)]
    seen_at = [{} for _ in range(n)]  # seen_at[a][cell]: the first step the cell was in a's window
    found = [NEVER] * n  # the first step at which the prey was in a's window
    for t in range(ep.max_steps):
        for a in range(n):
            w = ep.window(pos[a])
            for q in w:
                seen_at[a].setdefault(q, t)
            if ep.prey in w:
                found[a] = min(found[a], t)
        claimed = set()
        moves = list(pos)
        for a in range(n):
            if on_prey[a]:
                continue
            told = [b for b in range(n) if b != a] if shared else []
            if found[a] <= t or any(found[b] <= t - delay for b in told):
                moves[a] = toward(pos[a], ep.prey)
                continue
            known = set(seen_at[a]).union(
                *({q for q, s in seen_at[b].items() if s <= t - delay} for b in told))
            unseen = [q for q in cells if q not in known]
            free = [q for q in unseen if q not in claimed] or unseen
            if not free:
                continue
            target = min(free, key=lambda q: (manhattan(pos[a], q), q))
            if shared:
                claimed.add(target)
            moves[a] = toward(pos[a], target)
        pos = moves
        on_prey = [p == ep.prey for p in pos]
        if all(on_prey):
            return t + 1, True
    return ep.max_steps, False


def oracle(ep):
    """Every predator walks straight to the prey; returns (steps taken, success)."""
    steps = max(manhattan(p, ep.prey) for p in ep.starts)
    return (steps, True) if steps <= ep.max_steps else (ep.max_steps, False)


def evaluate(files):
    """{policy: [sum of steps taken, episodes succeeded]} over the replay files."""
    out = {k: [0.0, 0] for k in POLICIES}
    for path in files:
        with open(path) as f:
            ep = Episode([json.loads(line) for line in f])
        results = {"learnt": (ep.learnt_steps, ep.learnt_success), "search": play(ep, False),
                   "shared": play(ep, True), "shared_same_step": play(ep, True, delay=0),
                   "oracle": oracle(ep)}
        for k, (steps, ok) in results.items():
            out[k][0] += steps
            out[k][1] += ok
    return out


def main():
    args, files = parse_replay_args(__doc__, json_flag=True)
    try:
        res = evaluate(files)
    except (ValueError, KeyError) as e:
        sys.exit(f"{args.replays}: {e}")
    n = len(files)
    if args.json:
        print(json.dumps({"episodes": n, **{
            k: {"steps_taken": v[0] / n, "success": v[1] / n} for k, v in res.items()}}))
        return
    print(f"{n} episodes of {args.replays}")
    print("| policy | steps taken | success % |")
    print("|---|---|---|")
    for k, (steps, ok) in res.items():
        print(f"| {k} | {steps / n:.2f} | {100 * ok / n:.1f} |")


if __name__ == "__main__":
    main()
