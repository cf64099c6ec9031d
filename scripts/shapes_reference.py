#!/usr/bin/env python3
"""Hand-written reference policies for SHAPES, on the scenes and starts of a directory of replays.

Usage: scripts/shapes_reference.py REPLAY_DIR [--json]   (from `tarmac replay` of a SHAPES model)

What success can a policy reach in these episodes? The script plays three scripted policies on
each replay's image from its agents' start positions, with the environment's moves (`step_size`
pixels, clamped to the image) and episode length, and scores them as the environment does (every
agent on its goal after the last step):
- `search`: no communication. An agent sees its 5x5 patch. It knows the cell grid and that a
  shape covers its cell's centre, so it walks to the nearest cell whose centre it has not yet
  seen, until a goal pixel has been in its patch; then it walks to the nearest goal pixel it has
  seen and stays there.
- `shared`: `search` with perfect, free communication: every agent knows every pixel any agent
  has seen so far, and agents still searching split the unseen cells (each takes the nearest one
  that no agent before it took this step).
- `oracle`: each agent knows the image and takes a shortest path to its nearest goal pixel. No
  policy can do better.
The learnt policies' success in the same episodes is the replays' own (`learnt`).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from shapes_failures import Scene, parse_goal  # noqa: E402
from replay_util import parse_replay_args  # noqa: E402

HALF = 2  # the 5x5 patch
INF = 10 ** 9


def line_distances(size, step):
    """d[x][t]: fewest moves from x to t on one axis, moves of +-step clamped to [0, size)."""
    d = [[INF] * size for _ in range(size)]
    for x in range(size):
        d[x][x] = 0
        frontier = [x]
        while frontier:
            nxt = []
            for y in frontier:
                for z in (max(0, y - step), min(size - 1, y + step)):
                    if d[x][z] == INF:
                        d[x][z] = d[x][y] + 1
                        nxt.append(z)
            frontier = nxt
    return d


class Episode:
    """One replay's scene, goals, start positions, episode length and step size."""

    def __init__(self, rows):
        head = rows[0]
        if head.get("env", {}).get("name") != "shapes":
            raise ValueError("not a SHAPES replay")
        params = head["env"].get("params", {})
        self.scene = Scene(head["scene"])
        self.size = self.scene.size
        self.step = int(params.get("step_size", head["scene"].get("step_size", 2)))
        self.max_steps = int(head.get("max_steps", params.get("max_steps", 30)))
        steps = [r for r in rows if "t" in r]
        self.goals = [parse_goal(a["goal"]) for a in steps[0]["agents"]]
        self.starts = [tuple(a["pos"]) for a in steps[0]["agents"]]
        self.learnt = bool(rows[-1].get("success"))
        self.learnt_on = [self.scene.on(g, *p) for g, p in
                          zip(self.goals, map(tuple, rows[-1]["final_positions"]))]
        c = self.scene.cell
        # Positions from which a cell's central 2x2 pixels lie in the patch.
        self.cell_regions = [
            ((i * c + c // 2 - 1 - HALF, i * c + c // 2 + HALF),
             (j * c + c // 2 - 1 - HALF, j * c + c // 2 + HALF))
            for i in range(self.size // c) for j in range(self.size // c)]


class Mover:
    """Distances and moves on the image's move graph (the two axes are independent)."""

    def __init__(self, size, step):
        self.d = line_distances(size, step)
        self.size, self.step = size, step

    def to_pixel(self, p, q):
        return self.d[p[0]][q[0]] + self.d[p[1]][q[1]]

    def to_region(self, p, region):
        (r0, r1), (c0, c1) = region
        rows = range(max(0, r0), min(self.size - 1, r1) + 1)
        cols = range(max(0, c0), min(self.size - 1, c1) + 1)
        return min(self.d[p[0]][r] for r in rows) + min(self.d[p[1]][c] for c in cols)

    def toward(self, p, dist):
        """The neighbour of p with the smallest dist() (p itself when none is closer)."""
        s, last = self.step, self.size - 1
        best, best_d = p, dist(p)
        for q in ((max(0, p[0] - s), p[1]), (min(last, p[0] + s), p[1]),
                  (p[0], max(0, p[1] - s)), (p[0], min(last, p[1] + s))):
            dq = dist(q)
            if dq < best_d:
                best, best_d = q, dq
        return best


def patch(p, size):
    return [(r, c) for r in range(max(0, p[0] - HALF), min(size, p[0] + HALF + 1))
            for c in range(max(0, p[1] - HALF), min(size, p[1] + HALF + 1))]


def play(ep, mover, shared):
    """Plays `search` (shared=False) or `shared`; returns whether each agent ends on its goal."""
    n = len(ep.starts)
    pos = list(ep.starts)
    views = [set() for _ in range(1 if shared else n)]
    for _ in range(ep.max_steps):
        for a in range(n):
            views[0 if shared else a].update(patch(pos[a], ep.size))
        claimed = set()
        for a in range(n):
            seen = views[0 if shared else a]
            goal = ep.goals[a]
            if ep.scene.on(goal, *pos[a]):
                continue
            known = [q for q in seen if ep.scene.on(goal, *q)]
            if known:
                pos[a] = mover.toward(pos[a], lambda p: min(mover.to_pixel(p, q) for q in known))
                continue
            open_cells = [k for k in range(len(ep.cell_regions))
                          if not any(q in seen for q in centre_pixels(ep, k))]
            if not open_cells:
                continue
            free = [k for k in open_cells if k not in claimed] or open_cells
            k = min(free, key=lambda k: (mover.to_region(pos[a], ep.cell_regions[k]), k))
            if shared:
                claimed.add(k)
            region = ep.cell_regions[k]
            pos[a] = mover.toward(pos[a], lambda p: mover.to_region(p, region))
    return [ep.scene.on(g, *p) for g, p in zip(ep.goals, pos)]


def centre_pixels(ep, k):
    c = ep.scene.cell
    i, j = divmod(k, ep.size // c)
    m = c // 2
    return [(i * c + m - 1 + dr, j * c + m - 1 + dc) for dr in (0, 1) for dc in (0, 1)]


def oracle(ep, mover):
    """Whether each agent can reach a goal pixel within the episode."""
    goal_pixels = [[(r, c) for r in range(ep.size) for c in range(ep.size)
                    if ep.scene.on(g, r, c)] for g in ep.goals]
    return [min((mover.to_pixel(p, q) for q in pix), default=INF) <= ep.max_steps
            for p, pix in zip(ep.starts, goal_pixels)]


def evaluate(files):
    """{policy: [episodes succeeded, agents on goal, agents]} over the replay files."""
    out = {k: [0, 0, 0] for k in ("learnt", "search", "shared", "oracle")}
    movers = {}
    for path in files:
        with open(path) as f:
            ep = Episode([json.loads(line) for line in f])
        mover = movers.setdefault((ep.size, ep.step), Mover(ep.size, ep.step))
        results = {"learnt": ep.learnt_on, "search": play(ep, mover, False),
                   "shared": play(ep, mover, True), "oracle": oracle(ep, mover)}
        for k, on in results.items():
            out[k][0] += all(on)
            out[k][1] += sum(on)
            out[k][2] += len(on)
    return out


def main():
    args, files = parse_replay_args(__doc__, json_flag=True)
    res = evaluate(files)
    if args.json:
        print(json.dumps({"episodes": len(files), **{
            k: {"success": v[0] / len(files), "on_goal_final": v[1] / v[2]}
            for k, v in res.items()}}))
        return
    print(f"{len(files)} episodes of {args.replays}")
    print("| policy | success % | agents on goal at the end % |")
    print("|---|---|---|")
    for k, (ok, on, agents) in res.items():
        print(f"| {k} | {100 * ok / len(files):.1f} | {100 * on / agents:.1f} |")


if __name__ == "__main__":
    main()
