// Planned joint searches of Predator-Prey with vision 0 (the easy preset) and
// every view shared at the same step: how few steps the episodes allow.
//
// With vision 0 a predator's view says only "not here" until one of them lands
// on the prey, which every predator can foresee. So with perfect same-step
// messages the best policy is a joint path fixed from the start cells, then a
// straight walk of every predator to the prey. If the prey's cell q is first
// covered after t moves, the episode takes
//   steps(q) = min(t + max_i dist(p_i(t), q), max_steps)
// (dist: Manhattan distance, p_i(t): predator i's cell after t moves), and a
// cell never covered within max_steps costs max_steps. A plan's expected
// steps are the mean of steps(q) over the cells not under a predator at the
// start, where the environment's reset puts the prey uniformly. This is a
// bound for every learnt policy of the easy preset: none sees more than these
// views (scripts/pp_plan.py is the same model in Python, with a weaker bound).
// PlanGrid::message_delay = 1 prices the same plans for views heard one step
// late (1-round models), a bound for those.
#ifndef TARMAC_EVAL_PP_PLAN_H_
#define TARMAC_EVAL_PP_PLAN_H_

#include <cstdint>
#include <vector>

namespace tarmac {

// Grid and episode of a planned search.
struct PlanGrid {
  int dim = 5;         // the grid is dim x dim, cells r * dim + c
  int max_steps = 20;  // the episode's step limit
  // 0: every view is heard at the same step (2-round models with same-step
  // rounds, IC3Net's comm passes). 1: views are heard one step late, as with
  // one round (the paper's eq. 4, a message of step t read at t + 1): the
  // predators not on a cell found after t moves make move t + 1 unaware, so it
  // costs min(t + 1 + max_j dist(p_j(t + 1), q), max_steps) over those
  // predators, or t if every predator is on it.
  int message_delay = 0;
};

// A joint search and its cost.
struct JointPlan {
  // Sum of steps(q) over the prey cells q (divide by `prey_cells` for the
  // expectation).
  int64_t total_steps = 0;
  int prey_cells = 0;
  // cells[t][i]: predator i's cell after t moves (cells[0] are the starts, in
  // ascending order; each row is sorted, the predators being interchangeable).
  std::vector<std::vector<int>> cells;
  // Partial plans scored by the search.
  int64_t expanded = 0;
  // True when the search proved this plan the best one (exact_joint_search
  // within its node limit); a beam search never proves it.
  bool optimal = false;

  double expected_steps() const {
    return prey_cells ? static_cast<double>(total_steps) / prey_cells : 0;
  }
};

// Lower bound on the summed steps(q) of the cells still unseen (`unseen`, a
// bit set of cell indices) when the predators stand on `cells` after `t`
// moves. A cell q is first covered at some step tau >= t + max(1, min_i
// dist(p_i, q)), at most one new cell per predator per step, and then costs at
// least min(max(tau, t + max_i dist(p_i, q)), max_steps); the bound is the
// least sum over such schedules, which earliest-deadline-first attains
// (exchange argument: the cost is Monge in (tau, deadline)).
int64_t remaining_steps_bound(const PlanGrid& grid,
                              const std::vector<int>& cells, int t,
                              uint64_t unseen);

// The best joint search found by a beam search over joint moves: at each step
// every kept plan is extended by every joint move, plans reaching the same
// cells with the same unseen set (and, with a message delay, the same cells
// found but not yet priced) keep the cheapest, and the `beam` plans of
// lowest cost so far plus remaining_steps_bound() are kept. `starts` are
// distinct cell indices. The result is the cost of a plan that exists, so an
// upper bound on the best one.
JointPlan beam_joint_search(const PlanGrid& grid,
                            const std::vector<int>& starts, int beam);

// The best joint search, by depth-first branch and bound from the plan of
// `upper` (a beam_joint_search result, or an empty plan), pruning with
// remaining_steps_bound() and a table of the cheapest cost seen for each
// (step, cells, unseen and unpriced sets). Stops after `node_limit` partial
// plans; the result has `optimal` set only if the search finished.
JointPlan exact_joint_search(const PlanGrid& grid,
                             const std::vector<int>& starts,
                             const JointPlan& upper, int64_t node_limit);

// A set of start cells standing for its class under the 8 symmetries of the
// square grid, with the number of sets in that class.
struct StartClass {
  std::vector<int> cells;  // ascending; the least member of its class
  int count = 0;
};

// Every set of `predators` distinct cells of a dim x dim grid, grouped by the
// grid's symmetries (plans and their costs are invariant under them). The
// counts sum to C(dim^2, predators); the reset draws each set equally often.
std::vector<StartClass> start_classes(int dim, int predators);

}  // namespace tarmac

#endif  // TARMAC_EVAL_PP_PLAN_H_
