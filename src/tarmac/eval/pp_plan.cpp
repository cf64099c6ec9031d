#include "tarmac/eval/pp_plan.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>

namespace tarmac {
namespace {

constexpr int kMaxPredators = 4;
// Distances are below 2 * dim <= 16.
constexpr int kSpan = 16;
constexpr int64_t kNoPlan = std::numeric_limits<int64_t>::max();

using Cells = std::array<uint8_t, kMaxPredators>;

// Distances and moves of one grid, and the cost rules of the header.
class Planner {
 public:
  Planner(const PlanGrid& grid, int predators)
      : grid_(grid), n_(predators), cells_(grid.dim * grid.dim) {
    if (grid.message_delay < 0 || grid.message_delay > 1)
      throw std::invalid_argument("pp plan: message_delay must be 0 or 1");
    if (grid.dim < 1 || cells_ > 64)
      throw std::invalid_argument("pp plan: dim must be 1..8 (a 64-cell set)");
    if (predators < 1 || predators > kMaxPredators)
      throw std::invalid_argument("pp plan: 1.." +
                                  std::to_string(kMaxPredators) + " predators");
    if (grid.max_steps < 1)
      throw std::invalid_argument("pp plan: max_steps must be positive");
    dist_.assign(cells_ * cells_, 0);
    next_.resize(cells_);
    const int d = grid.dim;
    for (int p = 0; p < cells_; ++p) {
      for (int q = 0; q < cells_; ++q)
        dist_[p * cells_ + q] =
            std::abs(p / d - q / d) + std::abs(p % d - q % d);
      // IC3Net's order (up, right, down, left, stay), clamped at the border.
      const int r = p / d, c = p % d;
      const int moves[5][2] = {{-1, 0}, {0, 1}, {1, 0}, {0, -1}, {0, 0}};
      for (const auto& m : moves) {
        const int q =
            std::clamp(r + m[0], 0, d - 1) * d + std::clamp(c + m[1], 0, d - 1);
        if (std::find(next_[p].begin(), next_[p].end(), q) == next_[p].end())
          next_[p].push_back(q);
      }
      std::sort(next_[p].begin(), next_[p].end());
    }
  }

  int predators() const { return n_; }
  int max_steps() const { return grid_.max_steps; }
  int dist(int p, int q) const { return dist_[p * cells_ + q]; }

  // Every joint move of the predators on `pos`: entry i is predator i's next
  // cell. Without a message delay only the set of cells matters, so each set
  // comes once, sorted; with it, which predator went where matters for the
  // cells found at this step, so every assignment comes.
  std::vector<Cells> joint_moves(const Cells& pos) const {
    std::vector<Cells> out(1, Cells{});
    for (int i = 0; i < n_; ++i) {
      std::vector<Cells> grown;
      grown.reserve(out.size() * next_[pos[i]].size());
      for (const Cells& o : out)
        for (int q : next_[pos[i]]) {
          Cells g = o;
          g[i] = static_cast<uint8_t>(q);
          grown.push_back(g);
        }
      out.swap(grown);
    }
    if (grid_.message_delay) return out;
    for (Cells& o : out) std::sort(o.begin(), o.begin() + n_);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // steps(q) of a prey cell first covered after t moves, the predators then
  // on `pos`.
  int cost_at(const Cells& pos, int q, int t) const {
    int far = 0;
    for (int i = 0; i < n_; ++i) far = std::max(far, dist(pos[i], q));
    return std::min(t + far, grid_.max_steps);
  }

  // A plan at step t - 1 on `from` with `pending` cells found there (message
  // delay 1), moved by `move` (entry i: predator i's cell) at step t: the
  // cells left unseen and found-but-unpriced, its cost so far, and whether it
  // is complete (nothing left, or the step limit), in which case `total` adds
  // max_steps for every cell never covered. `pos` is the sorted move.
  struct Step {
    Cells pos;
    uint64_t left;
    uint64_t pending;
    int64_t cost;
    bool complete;
    int64_t total;
  };
  Step extend(const Cells& from, const Cells& move, int t, uint64_t unseen,
              uint64_t pending, int64_t cost) const {
    const int limit = grid_.max_steps;
    Step s{move, unseen, 0, cost, false, 0};
    // Cells found at t - 1: the others heard of it only now, after this
    // step's blind move; the finders stay on it.
    for (uint64_t u = pending; u; u &= u - 1) {
      const int q = __builtin_ctzll(u);
      int far = 0;
      for (int i = 0; i < n_; ++i)
        if (from[i] != q) far = std::max(far, dist(move[i], q));
      s.cost += std::min(t + far, limit);
    }
    for (int i = 0; i < n_; ++i) {
      const int q = move[i];
      const uint64_t bit = uint64_t{1} << q;
      if (!(s.left & bit)) continue;
      s.left &= ~bit;
      bool all_there = true;
      for (int j = 0; j < n_; ++j) all_there &= move[j] == q;
      if (grid_.message_delay && !all_there && t < limit) {
        s.pending |= bit;
      } else {
        s.cost += cost_at(move, q, t);
      }
    }
    std::sort(s.pos.begin(), s.pos.begin() + n_);
    s.complete = (!s.left && !s.pending) || t == limit;
    if (s.complete)
      s.total = s.cost + int64_t{__builtin_popcountll(s.left)} * limit;
    return s;
  }

  // Least cost of the cells found at step t and not yet priced: each
  // predator not on such a cell is at least its distance from it.
  int64_t pending_bound(const Cells& pos, int t, uint64_t pending) const {
    int64_t sum = 0;
    for (uint64_t u = pending; u; u &= u - 1) {
      const int q = __builtin_ctzll(u);
      int far = 0;
      for (int i = 0; i < n_; ++i) far = std::max(far, dist(pos[i], q));
      sum += std::min(t + far, grid_.max_steps);
    }
    return sum;
  }

  int64_t bound(const Cells& pos, int t, uint64_t unseen) const {
    const int limit = grid_.max_steps;
    // released[k][D]: cells first coverable k moves from now whose deadline
    // (t + D) is D moves from now; distances are below 2 * dim.
    const int span = 2 * grid_.dim;
    std::array<int, kSpan * kSpan> released{};
    std::array<int, kSpan> avail{};
    int left = 0;
    for (uint64_t u = unseen; u; u &= u - 1) {
      const int q = __builtin_ctzll(u);
      int near = span, far = 0;
      for (int i = 0; i < n_; ++i) {
        near = std::min(near, dist(pos[i], q));
        far = std::max(far, dist(pos[i], q));
      }
      ++released[std::max(1, near) * span + far];
      ++left;
    }
    int64_t sum = 0;
    for (int k = 1; left > 0; ++k) {
      if (k < span)
        for (int D = 0; D < span; ++D) avail[D] += released[k * span + D];
      // Earliest deadline first, one new cell per predator.
      int slots = n_;
      for (int D = 0; D < span && slots > 0; ++D) {
        const int take = std::min(slots, avail[D]);
        avail[D] -= take;
        slots -= take;
        left -= take;
        sum += int64_t{take} * std::min(std::max(t + k, t + D), limit);
      }
    }
    return sum;
  }

 private:
  PlanGrid grid_;
  int n_;
  int cells_;
  std::vector<int> dist_;
  std::vector<std::vector<int>> next_;
};

Cells to_cells(const std::vector<int>& v) {
  Cells c{};
  for (size_t i = 0; i < v.size(); ++i) c[i] = static_cast<uint8_t>(v[i]);
  std::sort(c.begin(), c.begin() + v.size());
  return c;
}

std::vector<int> from_cells(const Cells& c, int n) {
  return std::vector<int>(c.begin(), c.begin() + n);
}

// The prey cells of a start (bit set) after checking the start cells.
uint64_t prey_cells_of(const PlanGrid& grid, const std::vector<int>& starts) {
  const int cells = grid.dim * grid.dim;
  if (cells > 64)
    throw std::invalid_argument("pp plan: dim must be 1..8 (a 64-cell set)");
  uint64_t all = cells == 64 ? ~uint64_t{0} : (uint64_t{1} << cells) - 1;
  for (int s : starts) {
    if (s < 0 || s >= cells)
      throw std::invalid_argument("pp plan: start cell " + std::to_string(s) +
                                  " is off the grid");
    if (!(all >> s & 1))
      throw std::invalid_argument("pp plan: start cell " + std::to_string(s) +
                                  " is given twice");
    all &= ~(uint64_t{1} << s);
  }
  if (!all) throw std::invalid_argument("pp plan: no cell left for the prey");
  return all;
}

struct BeamNode {
  uint64_t unseen;
  uint64_t pending;  // found at this step, priced at the next (delay 1)
  Cells pos;
  int64_t cost;   // summed steps of the cells covered so far
  int64_t score;  // cost plus the bound on the rest
  int parent;     // index in the previous step's kept nodes
};

}  // namespace

int64_t remaining_steps_bound(const PlanGrid& grid,
                              const std::vector<int>& cells, int t,
                              uint64_t unseen) {
  Planner planner(grid, static_cast<int>(cells.size()));
  return planner.bound(to_cells(cells), t, unseen);
}

JointPlan beam_joint_search(const PlanGrid& grid,
                            const std::vector<int>& starts, int beam) {
  if (beam < 1) throw std::invalid_argument("pp plan: beam must be positive");
  const uint64_t prey = prey_cells_of(grid, starts);
  Planner planner(grid, static_cast<int>(starts.size()));
  const int n = planner.predators();
  JointPlan out;
  out.prey_cells = __builtin_popcountll(prey);

  std::vector<std::vector<BeamNode>> kept;
  kept.push_back({{prey, 0, to_cells(starts), 0,
                   planner.bound(to_cells(starts), 0, prey), -1}});
  int64_t best = kNoPlan;
  int best_step = 0, best_parent = -1;
  Cells best_cells{};
  for (int t = 1; t <= planner.max_steps() && !kept.back().empty(); ++t) {
    std::vector<BeamNode> cand;
    const auto& frontier = kept.back();
    for (int idx = 0; idx < static_cast<int>(frontier.size()); ++idx) {
      const BeamNode& node = frontier[idx];
      for (const Cells& move : planner.joint_moves(node.pos)) {
        const Planner::Step s = planner.extend(node.pos, move, t, node.unseen,
                                               node.pending, node.cost);
        ++out.expanded;
        if (s.complete) {
          if (s.total < best) {
            best = s.total;
            best_step = t;
            best_parent = idx;
            best_cells = s.pos;
          }
          continue;
        }
        cand.push_back({s.left, s.pending, s.pos, s.cost, 0, idx});
      }
    }
    // Same cells, unseen and pending sets: only the cheapest can lead to the
    // best plan.
    auto key = [](const BeamNode& a) {
      return std::make_tuple(a.pos, a.unseen, a.pending);
    };
    std::sort(cand.begin(), cand.end(),
              [&key](const BeamNode& a, const BeamNode& b) {
                if (key(a) != key(b)) return key(a) < key(b);
                return a.cost < b.cost;
              });
    cand.erase(std::unique(cand.begin(), cand.end(),
                           [&key](const BeamNode& a, const BeamNode& b) {
                             return key(a) == key(b);
                           }),
               cand.end());
    for (BeamNode& c : cand)
      c.score = c.cost + planner.bound(c.pos, t, c.unseen) +
                planner.pending_bound(c.pos, t, c.pending);
    auto by_score = [&key](const BeamNode& a, const BeamNode& b) {
      if (a.score != b.score) return a.score < b.score;
      return key(a) < key(b);
    };
    if (static_cast<int>(cand.size()) > beam) {
      std::nth_element(cand.begin(), cand.begin() + beam, cand.end(), by_score);
      cand.resize(beam);
    }
    std::sort(cand.begin(), cand.end(), by_score);
    // The bound is a lower bound: no kept plan can beat one already complete.
    if (!cand.empty() && cand.front().score >= best) cand.clear();
    kept.push_back(std::move(cand));
  }
  out.total_steps = best;
  out.cells.assign(best_step + 1, {});
  out.cells[best_step] = from_cells(best_cells, n);
  for (int t = best_step - 1, idx = best_parent; t >= 0; --t) {
    out.cells[t] = from_cells(kept[t][idx].pos, n);
    idx = kept[t][idx].parent;
  }
  return out;
}

namespace {

// Depth-first branch and bound of exact_joint_search().
class BranchAndBound {
 public:
  BranchAndBound(const Planner& planner, int64_t node_limit)
      : planner_(planner), limit_(node_limit) {}

  void run(const Cells& start, uint64_t prey, int64_t upper,
           std::vector<Cells> upper_path) {
    best_ = upper;
    best_path_ = std::move(upper_path);
    path_.assign(1, start);
    visit(start, 0, prey, 0, 0);
  }

  int64_t best() const { return best_; }
  const std::vector<Cells>& best_path() const { return best_path_; }
  int64_t expanded() const { return expanded_; }
  bool finished() const { return !aborted_; }

 private:
  struct Child {
    int64_t score, cost;
    uint64_t left, pending;
    Cells pos;
  };

  void visit(const Cells& pos, int t, uint64_t unseen, uint64_t pending,
             int64_t cost) {
    const int step = t + 1;
    std::vector<Child> children;
    for (const Cells& move : planner_.joint_moves(pos)) {
      if (++expanded_ > limit_) {
        aborted_ = true;
        return;
      }
      const Planner::Step s =
          planner_.extend(pos, move, step, unseen, pending, cost);
      if (s.complete) {
        if (s.total < best_) {
          best_ = s.total;
          best_path_ = path_;
          best_path_.push_back(s.pos);
        }
        continue;
      }
      const int64_t score = s.cost + planner_.bound(s.pos, step, s.left) +
                            planner_.pending_bound(s.pos, step, s.pending);
      if (score >= best_) continue;
      children.push_back({score, s.cost, s.left, s.pending, s.pos});
    }
    std::sort(children.begin(), children.end(),
              [](const Child& a, const Child& b) { return a.score < b.score; });
    for (const Child& ch : children) {
      if (aborted_) return;
      if (ch.score >= best_) break;
      // A cheaper way to the same step, cells, unseen and pending sets was
      // explored.
      const Key key{ch.left, ch.pending, ch.pos, step};
      auto it = seen_.find(key);
      if (it != seen_.end() && it->second <= ch.cost) continue;
      if (it != seen_.end()) {
        it->second = ch.cost;
      } else if (seen_.size() < kTableLimit) {
        seen_.emplace(key, ch.cost);
      }
      path_.push_back(ch.pos);
      visit(ch.pos, step, ch.left, ch.pending, ch.cost);
      path_.pop_back();
    }
  }

  struct Key {
    uint64_t unseen, pending;
    Cells pos;
    int step;
    bool operator==(const Key& o) const {
      return unseen == o.unseen && pending == o.pending && pos == o.pos &&
             step == o.step;
    }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      uint64_t h = (k.unseen * 0x9E3779B97F4A7C15ull) ^ k.pending;
      for (uint8_t c : k.pos) h = (h ^ c) * 0x100000001B3ull;
      return static_cast<size_t>(h ^ (static_cast<uint64_t>(k.step) << 56));
    }
  };
  // About 2 GB of table at most; past it the search stays exact, only slower.
  static constexpr size_t kTableLimit = 30'000'000;

  const Planner& planner_;
  int64_t limit_;
  int64_t expanded_ = 0;
  bool aborted_ = false;
  int64_t best_ = kNoPlan;
  std::vector<Cells> path_, best_path_;
  std::unordered_map<Key, int64_t, KeyHash> seen_;
};

}  // namespace

JointPlan exact_joint_search(const PlanGrid& grid,
                             const std::vector<int>& starts,
                             const JointPlan& upper, int64_t node_limit) {
  const uint64_t prey = prey_cells_of(grid, starts);
  Planner planner(grid, static_cast<int>(starts.size()));
  const int n = planner.predators();
  std::vector<Cells> upper_path;
  for (const auto& row : upper.cells) upper_path.push_back(to_cells(row));
  // An upper plan that is tied to the bound is kept: only strictly better
  // plans replace it, so start from one more than its cost.
  const int64_t start_best =
      upper.cells.empty() ? kNoPlan : upper.total_steps + 1;
  BranchAndBound search(planner, node_limit);
  search.run(to_cells(starts), prey, start_best, upper_path);
  JointPlan out;
  out.prey_cells = __builtin_popcountll(prey);
  out.total_steps = search.best() == start_best && !upper.cells.empty()
                        ? upper.total_steps
                        : search.best();
  for (const Cells& c : search.best_path())
    out.cells.push_back(from_cells(c, n));
  out.expanded = search.expanded();
  out.optimal = search.finished();
  return out;
}

std::vector<StartClass> start_classes(int dim, int predators) {
  if (dim < 1 || dim * dim > 64)
    throw std::invalid_argument("pp plan: dim must be 1..8 (a 64-cell set)");
  if (predators < 1 || predators > kMaxPredators || predators >= dim * dim)
    throw std::invalid_argument("pp plan: 1.." + std::to_string(kMaxPredators) +
                                " predators, fewer than the cells");
  auto image = [dim](int cell, int s) {
    const int r = cell / dim, c = cell % dim, m = dim - 1;
    const int rc[8][2] = {{r, c},     {c, m - r},    {m - r, m - c},
                          {m - c, r}, {r, m - c},    {c, r},
                          {m - r, c}, {m - c, m - r}};
    return rc[s][0] * dim + rc[s][1];
  };
  std::map<std::vector<int>, int> counts;
  std::vector<int> pick(predators);
  for (int i = 0; i < predators; ++i) pick[i] = i;
  const int cells = dim * dim;
  while (true) {
    std::vector<int> least;
    for (int s = 0; s < 8; ++s) {
      std::vector<int> img;
      for (int p : pick) img.push_back(image(p, s));
      std::sort(img.begin(), img.end());
      if (least.empty() || img < least) least = img;
    }
    ++counts[least];
    int i = predators - 1;
    while (i >= 0 && pick[i] == cells - predators + i) --i;
    if (i < 0) break;
    ++pick[i];
    for (int j = i + 1; j < predators; ++j) pick[j] = pick[j - 1] + 1;
  }
  std::vector<StartClass> out;
  for (const auto& [cells_of, count] : counts) out.push_back({cells_of, count});
  return out;
}

}  // namespace tarmac
