#!/usr/bin/env python3
"""Hand-written reference policies for Predator-Prey, on the episodes of a directory of replays.

Usage: scripts/pp_reference.py REPLAY_DIR [--phases] [--gates] [--json]   (from `tarmac replay` of a predator_prey model)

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
`--phases` splits each policy's steps in two: `find`, the steps until the first predator is on
the prey (all of them when none gets there), and `gather`, the steps after it until the episode
ends; `gather_bound` is the least `gather` the predators' cells at that moment allow (the largest
Manhattan distance from a predator to the prey). `gather_excess`, the mean of `gather -
gather_bound` over the successful episodes, is the time lost after the prey is found, which
perfect same-step messages bring to 0 (a failed episode's gather is cut by the step limit).
`arrival` is the predators' mean arrival: the mean over predators of the moves until each is on
the prey (the episode's steps for one that never gets there). With IC3Net's mixed reward (0 on the
prey) a predator's return is -0.05 x its own arrival, so `arrival` is what the predators' summed
returns measure, while `steps_taken` is the last arrival.
`--gates` adds the learnt policy's open gates by role: the fraction of the step rows in which a
living predator's gate was open, and the same for the prey when it takes part in communication
(`env.prey_comm`, the last agent slot); "-" (null in JSON) where the replays record no gates.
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
        # Step row t holds the cells after t moves; the footer the cells after the last one.
        n = int(scene["predators"])
        trail = [[tuple(a["pos"]) for a in r["agents"][:n]] for r in rows if "t" in r]
        trail.append([tuple(p) for p in footer["final_positions"][:n]])
        # Open gates and gate decisions by role, over the step rows (replays of gated models only).
        self.gates = {"predators": [0, 0], "prey": [0, 0]}
        for r in (r for r in rows if "t" in r):
            for i, a in enumerate(r["agents"]):
                if a.get("alive", True) and "gate_open" in a:
                    role = self.gates["prey" if i >= n else "predators"]
                    role[0] += bool(a["gate_open"])
                    role[1] += 1
        self.learnt_first = next(
            ((min(t, int(self.learnt_steps)), cells) for t, cells in enumerate(trail)
             if self.prey in cells), (int(self.learnt_steps), trail[-1]))
        # The footer's cells are those after the episode's last move, whatever rows precede it.
        steps = int(self.learnt_steps)
        self.learnt_arrivals = [
            next((min(t, steps) for t, cells in enumerate(trail[:-1]) if cells[i] == self.prey),
                 steps) for i in range(n)]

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


def phases(ep, steps, first):
    """(find, gather, gather_bound) of an episode of `ep` that took `steps` steps and whose first
    predator reached the prey after `first[0]` moves, the predators then on the cells `first[1]`."""
    t, cells = first
    return t, steps - t, max(manhattan(p, ep.prey) for p in cells)


def play(ep, shared, delay=1):
    """Plays `search` (shared=False) or `shared`, where a predator learns what another saw
    `delay` steps later; returns (steps taken, success)."""
    return play_traced(ep, shared, delay)[:2]


def play_traced(ep, shared, delay=1):
    """`play`, also returning (moves until the first predator is on the prey, the predators'
    cells then; all the steps and the last cells when no predator got there) and each predator's
    arrival (the moves until it is on the prey; the episode's steps if it never is)."""
    n = len(ep.starts)
    pos = list(ep.starts)
    on_prey = [False] * n
    cells = [(r, c) for r in range(ep.dim) for c in range(ep.dim)]
    seen_at = [{} for _ in range(n)]  # seen_at[a][cell]: the first step the cell was in a's window
    found = [NEVER] * n  # the first step at which the prey was in a's window
    first = None
    arrivals = [ep.max_steps] * n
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
        arrivals = [min(s, t + 1) if on else s for s, on in zip(arrivals, on_prey)]
        if any(on_prey) and first is None:
            first = (t + 1, list(pos))
        if all(on_prey):
            return t + 1, True, first, arrivals
    return ep.max_steps, False, first or (ep.max_steps, list(pos)), arrivals


def oracle(ep):
    """Every predator walks straight to the prey; returns (steps taken, success)."""
    return oracle_traced(ep)[:2]


def oracle_traced(ep):
    """`oracle`, also returning (moves until the first predator is on the prey, the predators'
    cells then) and each predator's arrival, as `play_traced` does."""
    dists = [manhattan(p, ep.prey) for p in ep.starts]
    steps = max(dists)
    t = min(min(dists), ep.max_steps)
    cells = list(ep.starts)
    for _ in range(t):
        cells = [toward(p, ep.prey) for p in cells]
    arrivals = [min(d, ep.max_steps) for d in dists]
    if steps > ep.max_steps:
        return ep.max_steps, False, (t, cells), arrivals
    return steps, True, (t, cells), arrivals


def evaluate(files, gates=None):
    """{policy: [sums of steps taken, success, find, gather, gather_bound, gather - gather_bound
    over the successful episodes, mean arrival]} over the replay files (see `phases`). A `gates`
    dict, if given, receives the learnt policy's [open, decisions] counts per role
    (Episode.gates)."""
    out = {k: [0.0] * 7 for k in POLICIES}
    for path in files:
        with open(path) as f:
            ep = Episode([json.loads(line) for line in f])
        if gates is not None:
            for role, counts in ep.gates.items():
                gates[role] = [g + c for g, c in zip(gates.get(role, (0, 0)), counts)]
        results = {"learnt": (ep.learnt_steps, ep.learnt_success, ep.learnt_first,
                              ep.learnt_arrivals),
                   "search": play_traced(ep, False), "shared": play_traced(ep, True),
                   "shared_same_step": play_traced(ep, True, delay=0),
                   "oracle": oracle_traced(ep)}
        for k, (steps, ok, first, arrivals) in results.items():
            find, gather, bound = phases(ep, steps, first)
            arrival = sum(arrivals) / len(arrivals)
            for i, v in enumerate((steps, ok, find, gather, bound, (gather - bound) * ok, arrival)):
                out[k][i] += v
    return out


PHASES = ("find", "gather", "gather_bound", "gather_excess", "arrival")


def main():
    args, files = parse_replay_args(
        __doc__, options=[(("--phases",), {"action": "store_true",
                                          "help": "also the find and gather phases"}),
                          (("--gates",), {"action": "store_true",
                                          "help": "also the learnt policy's open gates by role"})],
        json_flag=True)
    gates = {}
    try:
        res = evaluate(files, gates)
    except (ValueError, KeyError) as e:
        sys.exit(f"{args.replays}: {e}")
    n = len(files)
    cols = ("steps_taken", "success") + (PHASES if args.phases else ())
    # gather_excess is a mean over the successful episodes, every other column over all.
    means = {k: [v[i] / (max(v[1], 1) if c == "gather_excess" else n) for i, c in enumerate(cols)]
             for k, v in res.items()}
    open_frac = {role: (o / t if t else None) for role, (o, t) in gates.items()}
    if args.json:
        extra = {"learnt_gates_open": open_frac} if args.gates else {}
        print(json.dumps({"episodes": n, **{
            k: dict(zip(cols, m)) for k, m in means.items()}, **extra}))
        return
    print(f"{n} episodes of {args.replays}")
    print("| policy | steps taken | success % |" + "".join(f" {c} |" for c in cols[2:]))
    print("|---|---|---|" + "---|" * (len(cols) - 2))
    for k, m in means.items():
        print(f"| {k} | {m[0]:.2f} | {100 * m[1]:.1f} |" + "".join(f" {x:.2f} |" for x in m[2:]))
    if args.gates:
        print("\nlearnt policy, gates open: " + ", ".join(
            f"{role} " + ("-" if f is None else f"{100 * f:.1f}%") for role, f in open_frac.items()))


if __name__ == "__main__":
    main()
