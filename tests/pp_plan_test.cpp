// The planned joint searches of easy Predator-Prey (tarmac/eval/pp_plan.h):
// hand-worked plans, and the beam, the branch and bound and the bound against
// an exhaustive dynamic program over every joint path on small grids.
#include "tarmac/eval/pp_plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <unordered_map>

namespace tarmac {
namespace {

// Exhaustive minimum of the summed steps over every joint path from `pos`
// after `t` moves with `unseen` cells left (memoised on the whole state).
class Exhaustive {
 public:
  explicit Exhaustive(PlanGrid grid) : g_(grid) {}

  int64_t best(std::vector<int> pos, int t, uint64_t unseen) {
    std::sort(pos.begin(), pos.end());
    uint64_t key = unseen | static_cast<uint64_t>(t) << 32;
    for (size_t i = 0; i < pos.size(); ++i)
      key |= static_cast<uint64_t>(pos[i] + 1) << (40 + 6 * i);
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
    int64_t out = -1;
    for (const auto& moved : moves(pos)) {
      int64_t cost = 0;
      uint64_t left = unseen;
      for (int q : moved) {
        if (!(left >> q & 1)) continue;
        left &= ~(uint64_t{1} << q);
        int far = 0;
        for (int p : moved) far = std::max(far, dist(p, q));
        cost += std::min(t + 1 + far, g_.max_steps);
      }
      if (left && t + 1 < g_.max_steps) {
        cost += best(moved, t + 1, left);
      } else {
        cost += int64_t{__builtin_popcountll(left)} * g_.max_steps;
      }
      if (out < 0 || cost < out) out = cost;
    }
    memo_[key] = out;
    return out;
  }

 private:
  int dist(int p, int q) const {
    return std::abs(p / g_.dim - q / g_.dim) +
           std::abs(p % g_.dim - q % g_.dim);
  }
  std::vector<std::vector<int>> moves(const std::vector<int>& pos) const {
    std::vector<std::vector<int>> out(1);
    for (int p : pos) {
      std::vector<std::vector<int>> grown;
      const int r = p / g_.dim, c = p % g_.dim;
      const int d[5][2] = {{-1, 0}, {0, 1}, {1, 0}, {0, -1}, {0, 0}};
      for (const auto& o : out)
        for (const auto& m : d) {
          auto g = o;
          g.push_back(std::clamp(r + m[0], 0, g_.dim - 1) * g_.dim +
                      std::clamp(c + m[1], 0, g_.dim - 1));
          grown.push_back(g);
        }
      out.swap(grown);
    }
    return out;
  }

  PlanGrid g_;
  std::unordered_map<uint64_t, int64_t> memo_;
};

uint64_t prey_set(int dim, const std::vector<int>& starts) {
  uint64_t all = (uint64_t{1} << (dim * dim)) - 1;
  for (int s : starts) all &= ~(uint64_t{1} << s);
  return all;
}

TEST(PpPlan, OnePredatorSweepsATwoByTwoGrid) {
  // From (0,0) the three other cells are covered after 1, 2 and 3 moves and
  // a lone predator is already on the prey when it finds it: 1 + 2 + 3.
  PlanGrid grid{2, 20};
  JointPlan p = beam_joint_search(grid, {0}, 10);
  EXPECT_EQ(p.total_steps, 6);
  EXPECT_EQ(p.prey_cells, 3);
  EXPECT_DOUBLE_EQ(p.expected_steps(), 2.0);
  ASSERT_EQ(p.cells.size(), 4u);
  EXPECT_EQ(p.cells[0], std::vector<int>{0});
  JointPlan e = exact_joint_search(grid, {0}, JointPlan{}, 1000);
  EXPECT_TRUE(e.optimal);
  EXPECT_EQ(e.total_steps, 6);
}

TEST(PpPlan, TwoPredatorsMeetRatherThanSplit) {
  // Predators on (0,0) and (1,1), prey on (0,1) or (1,0). Splitting covers
  // both at once but leaves the other predator 2 away: 3 + 3. Meeting on
  // (0,1) costs 1 there, then both walk round to (1,0) by move 3: 1 + 3.
  PlanGrid grid{2, 20};
  JointPlan p = beam_joint_search(grid, {0, 3}, 100);
  EXPECT_EQ(p.total_steps, 4);
  EXPECT_EQ(p.cells[1][0], p.cells[1][1]);
  JointPlan e = exact_joint_search(grid, {3, 0}, JointPlan{}, 100000);
  EXPECT_TRUE(e.optimal);
  EXPECT_EQ(e.total_steps, 4);
}

TEST(PpPlan, CostsFollowThePlannedCells) {
  // Recompute the summed steps from the returned cells.
  PlanGrid grid{4, 20};
  const std::vector<int> starts = {0, 5, 15};
  JointPlan p = beam_joint_search(grid, starts, 200);
  uint64_t unseen = prey_set(4, starts);
  int64_t total = 0;
  for (size_t t = 1; t < p.cells.size(); ++t)
    for (int q : p.cells[t]) {
      if (!(unseen >> q & 1)) continue;
      unseen &= ~(uint64_t{1} << q);
      int far = 0;
      for (int c : p.cells[t])
        far = std::max(far, std::abs(c / 4 - q / 4) + std::abs(c % 4 - q % 4));
      total += std::min(static_cast<int>(t) + far, 20);
    }
  EXPECT_EQ(unseen, 0u);
  EXPECT_EQ(total, p.total_steps);
  for (size_t t = 1; t < p.cells.size(); ++t)
    for (size_t i = 0; i < p.cells[t].size(); ++i) {
      // Each row is sorted, so match every cell to some cell one move away.
      bool near = false;
      for (int prev : p.cells[t - 1])
        near |= std::abs(prev / 4 - p.cells[t][i] / 4) +
                    std::abs(prev % 4 - p.cells[t][i] % 4) <=
                1;
      EXPECT_TRUE(near) << "move " << t;
    }
}

TEST(PpPlan, ExactSearchAndWideBeamMatchEveryJointPathOnSmallGrids) {
  // (dim, predators, max_steps): the short limits make the cap bind.
  const int cases[][3] = {{3, 1, 8}, {3, 2, 4}, {3, 2, 8}, {3, 3, 3},
                          {3, 3, 6}, {4, 2, 4}, {4, 2, 6}};
  std::mt19937 rng(7);
  for (const auto& c : cases) {
    const int dim = c[0], n = c[1];
    const PlanGrid grid{dim, c[2]};
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<int> cells(dim * dim);
      for (int i = 0; i < dim * dim; ++i) cells[i] = i;
      std::shuffle(cells.begin(), cells.end(), rng);
      const std::vector<int> starts(cells.begin(), cells.begin() + n);
      SCOPED_TRACE(testing::Message()
                   << "dim " << dim << ", " << n << " predators, limit " << c[2]
                   << ", trial " << trial);
      const int64_t truth =
          Exhaustive(grid).best(starts, 0, prey_set(dim, starts));
      JointPlan e = exact_joint_search(grid, starts, JointPlan{}, 50'000'000);
      ASSERT_TRUE(e.optimal);
      EXPECT_EQ(e.total_steps, truth);
      EXPECT_EQ(beam_joint_search(grid, starts, 20000).total_steps, truth);
      JointPlan narrow = beam_joint_search(grid, starts, 1);
      EXPECT_GE(narrow.total_steps, truth);
      // From a beam plan the branch and bound still proves the best.
      JointPlan from = exact_joint_search(grid, starts, narrow, 50'000'000);
      EXPECT_TRUE(from.optimal);
      EXPECT_EQ(from.total_steps, truth);
    }
  }
}

// Summed steps of one joint path (path[t][i]: predator i after t moves) with
// views heard `delay` steps late, by the rules of PlanGrid::message_delay.
int64_t path_steps(const PlanGrid& g, const std::vector<std::vector<int>>& path,
                   uint64_t prey, int delay) {
  auto dist = [&g](int p, int q) {
    return std::abs(p / g.dim - q / g.dim) + std::abs(p % g.dim - q % g.dim);
  };
  int64_t total = 0;
  for (uint64_t u = prey; u; u &= u - 1) {
    const int q = __builtin_ctzll(u);
    int cost = g.max_steps;
    for (size_t t = 1; t < path.size(); ++t) {
      const auto& at = path[t];
      if (std::find(at.begin(), at.end(), q) == at.end()) continue;
      int far = 0;
      bool all = true;
      for (size_t i = 0; i < at.size(); ++i) {
        all &= at[i] == q;
        if (delay == 0) far = std::max(far, dist(at[i], q));
        if (delay == 1 && at[i] != q && t + 1 < path.size())
          far = std::max(far, dist(path[t + 1][i], q));
      }
      const int when = static_cast<int>(t) + (delay == 1 && !all ? 1 : 0);
      cost = std::min(when + far, g.max_steps);
      break;
    }
    total += cost;
  }
  return total;
}

TEST(PpPlan, OneStepLateViewsMatchEveryJointPath) {
  // Every joint path of max_steps moves (with the limit, later moves cannot
  // matter), each predator's moves enumerated separately.
  const int d[5][2] = {{-1, 0}, {0, 1}, {1, 0}, {0, -1}, {0, 0}};
  std::mt19937 rng(11);
  const int cases[][3] = {{2, 2, 4}, {3, 2, 4}, {3, 3, 3}};
  int later = 0;  // starts where hearing late costs steps
  for (const auto& c : cases) {
    const int dim = c[0], n = c[1];
    PlanGrid grid{dim, c[2], 1};
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<int> cells(dim * dim);
      for (int i = 0; i < dim * dim; ++i) cells[i] = i;
      std::shuffle(cells.begin(), cells.end(), rng);
      const std::vector<int> starts(cells.begin(), cells.begin() + n);
      const uint64_t prey = prey_set(dim, starts);
      int64_t truth = -1, same_step = -1;
      const int moves = grid.max_steps * n;
      std::vector<int> choice(moves, 0);
      while (true) {
        std::vector<std::vector<int>> path(1, starts);
        for (int t = 0; t < grid.max_steps; ++t) {
          std::vector<int> next(n);
          for (int i = 0; i < n; ++i) {
            const int p = path.back()[i];
            const auto& m = d[choice[t * n + i]];
            next[i] = std::clamp(p / dim + m[0], 0, dim - 1) * dim +
                      std::clamp(p % dim + m[1], 0, dim - 1);
          }
          path.push_back(next);
        }
        const int64_t late = path_steps(grid, path, prey, 1);
        const int64_t now = path_steps(grid, path, prey, 0);
        if (truth < 0 || late < truth) truth = late;
        if (same_step < 0 || now < same_step) same_step = now;
        int k = moves - 1;
        while (k >= 0 && choice[k] == 4) choice[k--] = 0;
        if (k < 0) break;
        ++choice[k];
      }
      SCOPED_TRACE(testing::Message()
                   << "dim " << dim << ", " << n << " predators, limit " << c[2]
                   << ", trial " << trial);
      JointPlan e = exact_joint_search(grid, starts, JointPlan{}, 50'000'000);
      ASSERT_TRUE(e.optimal);
      EXPECT_EQ(e.total_steps, truth);
      EXPECT_EQ(beam_joint_search(grid, starts, 20000).total_steps, truth);
      EXPECT_GE(beam_joint_search(grid, starts, 1).total_steps, truth);
      // Hearing late never helps.
      EXPECT_EQ(
          beam_joint_search(PlanGrid{dim, c[2], 0}, starts, 20000).total_steps,
          same_step);
      EXPECT_GE(truth, same_step);
      later += truth > same_step;
    }
  }
  EXPECT_GT(later, 0);
}

TEST(PpPlan, BoundNeverExceedsTheBestRemainingCost) {
  std::mt19937 rng(3);
  PlanGrid grid{3, 8};
  Exhaustive exhaustive(grid);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 3);
    std::vector<int> pos(n);
    for (int& p : pos) p = static_cast<int>(rng() % 9);
    const uint64_t unseen = rng() % 512;
    const int t = static_cast<int>(rng() % 4);
    if (!unseen) continue;
    const int64_t truth = exhaustive.best(pos, t, unseen);
    EXPECT_LE(remaining_steps_bound(grid, pos, t, unseen), truth)
        << "trial " << trial;
  }
  // Hand-worked: one predator on (0,0) of a 3x3 grid, cells (0,1), (0,2) and
  // (2,2) unseen: first coverable after 1, 2 and 4 moves, one cell per step.
  EXPECT_EQ(
      remaining_steps_bound(grid, {0}, 0, (1u << 1) | (1u << 2) | (1u << 8)),
      1 + 2 + 4);
  // Two cells both one move away from a lone predator: 1 + 2.
  EXPECT_EQ(remaining_steps_bound(grid, {4}, 0, (1u << 1) | (1u << 3)), 1 + 2);
}

TEST(PpPlan, StartClassesCoverEveryStartOnce) {
  const auto classes = start_classes(5, 3);
  int total = 0;
  for (const auto& c : classes) total += c.count;
  EXPECT_EQ(total, 2300);  // C(25, 3)
  // Classes of the 8 symmetries: between 2300 / 8 and 2300 of them.
  EXPECT_GE(classes.size(), 2300u / 8);
  EXPECT_LT(classes.size(), 2300u);
  // A symmetric function averages the same over classes as over all sets.
  auto spread = [](const std::vector<int>& cells) {
    double s = 0;
    for (int a : cells)
      for (int b : cells)
        s += std::abs(a / 5 - b / 5) + std::abs(a % 5 - b % 5);
    return s;
  };
  double direct = 0;
  int sets = 0;
  for (int a = 0; a < 25; ++a)
    for (int b = a + 1; b < 25; ++b)
      for (int c = b + 1; c < 25; ++c) {
        direct += spread({a, b, c});
        ++sets;
      }
  double weighted = 0;
  for (const auto& c : classes) weighted += c.count * spread(c.cells);
  EXPECT_NEAR(weighted / total, direct / sets, 1e-9);
}

TEST(PpPlan, BadInputIsRefusedWithItsReason) {
  PlanGrid grid{5, 20};
  EXPECT_THROW(beam_joint_search(grid, {0, 0, 1}, 10), std::invalid_argument);
  EXPECT_THROW(beam_joint_search(grid, {0, 25, 1}, 10), std::invalid_argument);
  EXPECT_THROW(beam_joint_search(grid, {}, 10), std::invalid_argument);
  EXPECT_THROW(beam_joint_search(grid, {0, 1, 2}, 0), std::invalid_argument);
  EXPECT_THROW(beam_joint_search(PlanGrid{9, 20}, {0}, 10),
               std::invalid_argument);
  EXPECT_THROW(start_classes(5, 0), std::invalid_argument);
  EXPECT_THROW(beam_joint_search(PlanGrid{5, 20, 2}, {0, 1, 2}, 10),
               std::invalid_argument);
}

}  // namespace
}  // namespace tarmac
