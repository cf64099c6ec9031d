// `tarmac pp-plan`: the fewest expected steps a joint search of Predator-Prey
// with vision 0 and perfect same-step messages takes (tarmac/eval/pp_plan.h),
// for given start cells or over the reset's whole start distribution.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/validators.h"
#include "tarmac/eval/pp_plan.h"

namespace tarmac::cli {
namespace {

struct PlanArgs {
  PlanGrid grid;
  int predators = 3;
  int beam = 1000;
  int64_t exact_nodes = 0;
  std::vector<int> start;
  bool json = false;
  bool show = false;
};

// Beam plan of one start, then the exact search from it when asked.
JointPlan plan_start(const PlanArgs& a, const std::vector<int>& start,
                     JointPlan* beam_plan) {
  *beam_plan = beam_joint_search(a.grid, start, a.beam);
  if (a.exact_nodes <= 0) return *beam_plan;
  return exact_joint_search(a.grid, start, *beam_plan, a.exact_nodes);
}

nlohmann::ordered_json plan_json(const JointPlan& p) {
  return {{"expected_steps", p.expected_steps()},
          {"total_steps", p.total_steps},
          {"prey_cells", p.prey_cells},
          {"optimal", p.optimal},
          {"expanded", p.expanded},
          {"cells", p.cells}};
}

void print_plan(const JointPlan& p, int dim) {
  for (size_t t = 0; t < p.cells.size(); ++t) {
    std::printf("  after %2zu moves:", t);
    for (int c : p.cells[t]) std::printf(" (%d,%d)", c / dim, c % dim);
    std::printf("\n");
  }
}

void run_one(const PlanArgs& a) {
  JointPlan beam;
  const JointPlan best = plan_start(a, a.start, &beam);
  if (a.json) {
    nlohmann::ordered_json j = {{"dim", a.grid.dim},
                                {"max_steps", a.grid.max_steps},
                                {"message_delay", a.grid.message_delay},
                                {"start", a.start},
                                {"beam", a.beam},
                                {"beam_plan", plan_json(beam)}};
    if (a.exact_nodes > 0) j["exact_plan"] = plan_json(best);
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  std::printf("beam %d: %.4f expected steps (%lld partial plans scored)\n",
              a.beam, beam.expected_steps(),
              static_cast<long long>(beam.expanded));
  if (a.exact_nodes > 0)
    std::printf("exact search: %.4f expected steps, %s (%lld nodes)\n",
                best.expected_steps(),
                best.optimal ? "proven best" : "node limit reached, not proven",
                static_cast<long long>(best.expanded));
  if (a.show) print_plan(best, a.grid.dim);
}

void run_all(const PlanArgs& a) {
  const auto classes = start_classes(a.grid.dim, a.predators);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  double beam_sum = 0, best_sum = 0;
  int64_t weight = 0, proven = 0, proven_weight = 0;
  for (size_t i = 0; i < classes.size(); ++i) {
    JointPlan beam;
    const JointPlan best = plan_start(a, classes[i].cells, &beam);
    const int count = classes[i].count;
    beam_sum += count * beam.expected_steps();
    best_sum += count * best.expected_steps();
    weight += count;
    if (best.optimal) {
      ++proven;
      proven_weight += count;
    }
    rows.push_back({{"start", classes[i].cells},
                    {"count", count},
                    {"beam_steps", beam.expected_steps()},
                    {"best_steps", best.expected_steps()},
                    {"optimal", best.optimal}});
    std::fprintf(stderr,
                 "\r[pp-plan] %zu/%zu start classes, mean so far %.4f (beam "
                 "%.4f), %lld proven best",
                 i + 1, classes.size(), best_sum / weight, beam_sum / weight,
                 static_cast<long long>(proven));
  }
  std::fprintf(stderr, "\n");
  if (a.json) {
    nlohmann::ordered_json j = {{"dim", a.grid.dim},
                                {"predators", a.predators},
                                {"max_steps", a.grid.max_steps},
                                {"message_delay", a.grid.message_delay},
                                {"beam", a.beam},
                                {"exact_nodes", a.exact_nodes},
                                {"start_sets", weight},
                                {"start_classes", classes.size()},
                                {"beam_mean_steps", beam_sum / weight},
                                {"best_mean_steps", best_sum / weight},
                                {"proven_classes", proven},
                                {"proven_start_sets", proven_weight},
                                {"classes", rows}};
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  std::printf("%lld start sets in %zu classes under the grid's symmetries\n",
              static_cast<long long>(weight), classes.size());
  std::printf("beam %d: mean %.4f expected steps over the starts\n", a.beam,
              beam_sum / weight);
  if (a.exact_nodes > 0)
    std::printf(
        "exact search (%lld nodes per start): mean %.4f; proven best on %lld "
        "classes (%lld of %lld start sets)\n",
        static_cast<long long>(a.exact_nodes), best_sum / weight,
        static_cast<long long>(proven), static_cast<long long>(proven_weight),
        static_cast<long long>(weight));
}

}  // namespace

void add_pp_plan_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "pp-plan",
      "Fewest expected steps of a Predator-Prey joint search with vision 0 and "
      "every view shared at the same step (the easy preset's bound), for one "
      "start or over every start");
  auto a = std::make_shared<PlanArgs>();
  cmd->add_option("--dim", a->grid.dim, "grid side (the easy preset: 5)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_option("--predators", a->predators, "number of predators")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
  cmd->add_option("--max-steps", a->grid.max_steps, "episode step limit")
      ->check(positive_int())
      ->capture_default_str();
  cmd->add_option("--message-delay", a->grid.message_delay,
                  "0: every view heard at the same step (2-round, same-step "
                  "rounds); 1: heard one step late (1 round, eq. 4)")
      ->check(CLI::Range(0, 1))
      ->capture_default_str();
  cmd->add_option("--beam", a->beam, "plans kept per step")
      ->check(positive_int())
      ->capture_default_str();
  cmd->add_option("--exact", a->exact_nodes,
                  "after the beam, a branch and bound of at most this many "
                  "nodes per start, which proves the best plan when it "
                  "finishes (0: beam only)")
      ->check(non_negative_int())
      ->capture_default_str();
  cmd->add_option("--start", a->start,
                  "start cells r * dim + c, one per predator (default: every "
                  "start of the reset, by symmetry class)")
      ->delimiter(',');
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->add_flag("--show", a->show, "print the plan's cells (with --start)");
  cmd->callback([a] {
    if (a->start.empty()) {
      run_all(*a);
      return;
    }
    if (static_cast<int>(a->start.size()) != a->predators)
      throw CLI::ValidationError(
          "--start", "gives " + std::to_string(a->start.size()) +
                         " cells for " + std::to_string(a->predators) +
                         " predators");
    run_one(*a);
  });
}

}  // namespace tarmac::cli
