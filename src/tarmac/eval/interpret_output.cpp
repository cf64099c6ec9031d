#include "tarmac/eval/interpret_output.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "tarmac/eval/interpret_plots.h"
#include "tarmac/eval/interpret_pp.h"
#include "tarmac/eval/interpret_strip.h"
#include "tarmac/util/file_io.h"
#include "tarmac/util/params.h"

namespace tarmac {
namespace {

using nlohmann::ordered_json;

ordered_json numbers(const std::vector<double>& values) {
  ordered_json out = ordered_json::array();
  for (double v : values) out.push_back(json_number(v));
  return out;
}

ordered_json common(const Interpretation& data, const std::string& name,
                    const std::string& paper_figure) {
  const ReplayHeader& h = data.header();
  ordered_json j;
  j["figure"] = name;
  j["paper"] = paper_figure;
  j["env"] = h.env_name;
  j["env_params"] = h.env_params;
  j["model"] = {{"comm", h.comm}, {"rounds", h.rounds}};
  if (h.round_timing != "next_step")
    j["model"]["round_timing"] = h.round_timing;
  j["checkpoint"] = h.checkpoint;
  j["seed"] = h.seed;
  j["greedy"] = h.greedy;
  j["episodes"] = data.episodes();
  return j;
}

ordered_json cell_json(const CellStats& stats) {
  ordered_json means = ordered_json::array(), counts = ordered_json::array();
  int64_t total = 0;
  for (int r = 0; r < stats.rows; ++r) {
    ordered_json mean_row = ordered_json::array(),
                 count_row = ordered_json::array();
    for (int c = 0; c < stats.cols; ++c) {
      mean_row.push_back(json_number(stats.mean(r, c)));
      const int64_t n = stats.count[static_cast<size_t>(r) * stats.cols + c];
      count_row.push_back(n);
      total += n;
    }
    means.push_back(std::move(mean_row));
    counts.push_back(std::move(count_row));
  }
  return {{"rows", stats.rows},
          {"cols", stats.cols},
          {"agent_steps", total},
          {"mean", means},
          {"count", counts}};
}

ordered_json heatmap_json(const Interpretation& data, const std::string& name) {
  const bool brake = name == "brake_heatmap";
  ordered_json j = common(data, name, brake ? "Figure 4a" : "Figure 4b");
  if (brake) {
    j["quantity"] =
        "mean probability of 'brake' over the alive agents at the cell where "
        "they decided";
  } else {
    j["quantity"] =
        "mean over agent-steps of the attention an agent receives: the mean of "
        "alpha_ji over the other alive receivers j != i (steps where it is "
        "alone are left out)";
    j["round"] = data.round();
  }
  j.update(cell_json(brake ? data.brake() : data.attention()));
  return j;
}

ordered_json active_json(const Interpretation& data) {
  ordered_json j = common(data, "active_vs_attended", "Figure 4c");
  j["round"] = data.round();
  j["threshold"] = data.options().threshold;
  j["definition"] = {
      {"active", "alive agents at decision step t"},
      {"attended",
       "alive agents i with alpha_ji > threshold for at least one other alive "
       "agent j at step t (self-attention excluded)"},
      {"shift",
       "pairs (active(t), attended(t + shift)) within an episode, for every t "
       "with t + shift < episode length"},
      {"spearman", "Pearson correlation of average ranks (ties averaged)"},
      {"pooled", "over all (episode, t) pairs"},
      {"pooled_active_ge2",
       "over the pairs with active(t) >= 2 (with fewer, attended is 0 by "
       "definition)"},
      {"mean_curves", "between mean_active(t) and mean_attended(t + shift)"}};
  std::vector<double> se_active, se_attended;
  j["mean_active"] =
      numbers(Interpretation::mean_curve(data.active(), &se_active));
  j["se_active"] = numbers(se_active);
  j["mean_attended"] =
      numbers(Interpretation::mean_curve(data.attended(), &se_attended));
  j["se_attended"] = numbers(se_attended);
  ordered_json shifts = ordered_json::array();
  for (int k = 0; k <= data.options().max_shift; ++k) {
    shifts.push_back(
        {{"shift", k},
         {"pairs", data.shifted_pairs(k)},
         {"pooled", json_number(data.shifted_spearman(k))},
         {"pairs_active_ge2", data.shifted_pairs(k, 2)},
         {"pooled_active_ge2", json_number(data.shifted_spearman(k, 2))},
         {"mean_curves", json_number(data.mean_curve_spearman(k))}});
  }
  j["spearman"] = std::move(shifts);
  j["paper_spearman"] = {{"shift_0", 0.49}, {"shift_3", 0.53}};
  return j;
}

}  // namespace

std::vector<std::string> interpretation_figure_names() {
  return {"brake_heatmap", "attention_heatmap", "active_vs_attended"};
}

void check_interpretation_figure(const std::string& name) {
  std::string known;
  for (const std::string& n : interpretation_figure_names()) {
    if (n == name) return;
    known += n + " ";
  }
  if (name == "all") return;
  throw InputError("unknown figure '" + name + "' (known: " + known + "all " +
                   kShapesStripFigure + " " + kPpAttentionFigure + ")");
}

std::string figure_base_path(const std::string& out_dir,
                             const std::string& name) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError("cannot create directory '" + out_dir + "'");
  return (std::filesystem::path(out_dir) / name).string();
}

ordered_json json_number(double v) {
  return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}

std::string interpretation_json(const Interpretation& data,
                                const std::string& name) {
  check_interpretation_figure(name);
  if (name == "active_vs_attended") return active_json(data).dump(1);
  return heatmap_json(data, name).dump(1);
}

std::vector<std::string> write_interpretation(const Interpretation& data,
                                              const std::string& name,
                                              const std::string& out_dir) {
  check_interpretation_figure(name);
  if (name == "all") {
    std::vector<std::string> files;
    for (const std::string& n : interpretation_figure_names()) {
      for (const std::string& f : write_interpretation(data, n, out_dir)) {
        files.push_back(f);
      }
    }
    return files;
  }
  const std::string base = figure_base_path(out_dir, name);
  std::vector<std::string> files = {base + ".png", base + ".json"};
  if (name == "brake_heatmap") {
    render_brake_heatmap(data).write_png(files[0]);
  } else if (name == "attention_heatmap") {
    render_attention_heatmap(data).write_png(files[0]);
  } else {
    render_active_vs_attended(data).write_png(files[0]);
    files.push_back(base + "_shift.png");
    render_shift_correlation(data).write_png(files.back());
  }
  write_text_file(files[1], interpretation_json(data, name) + "\n");
  return files;
}

}  // namespace tarmac
