#include "tarmac/eval/report.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "tarmac/util/params.h"

namespace tarmac {
namespace {

constexpr char kStepsColumn[] = "env_steps";

// Labels for the group-by keys: the last dotted component ("rounds" for
// "model.rounds") unless two keys share it.
std::vector<std::string> key_labels(const std::vector<std::string>& keys) {
  std::vector<std::string> labels;
  for (const auto& key : keys) {
    const auto dot = key.rfind('.');
    labels.push_back(dot == std::string::npos ? key : key.substr(dot + 1));
  }
  const std::set<std::string> distinct(labels.begin(), labels.end());
  return distinct.size() == labels.size() ? labels : keys;
}

std::string group_name(const RunData& run, const std::vector<std::string>& keys,
                       const std::vector<std::string>& labels) {
  if (keys.empty()) return default_group_name(run.dir);
  std::string name;
  for (size_t i = 0; i < keys.size(); ++i) {
    name += (i ? ", " : "") + labels[i] + "=" + run.config_value(keys[i]);
  }
  return name;
}

// The config entries on which all `runs` agree.
std::map<std::string, std::string> shared_config(
    const std::vector<const RunData*>& runs) {
  std::map<std::string, std::string> shared = runs.front()->config;
  for (const RunData* run : runs) {
    for (auto it = shared.begin(); it != shared.end();) {
      const auto other = run->config.find(it->first);
      if (other == run->config.end() || other->second != it->second) {
        it = shared.erase(it);
      } else {
        ++it;
      }
    }
  }
  return shared;
}

// The value of the piecewise-linear curve (x, y) at g, with x increasing and
// x.front() <= g <= x.back().
double interpolate(const std::vector<double>& x, const std::vector<double>& y,
                   double g) {
  const size_t i = std::lower_bound(x.begin(), x.end(), g) - x.begin();
  if (x[i] == g) return y[i];
  const double t = (g - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + t * (y[i] - y[i - 1]);
}

Curve build_curve(const std::vector<const RunData*>& runs,
                  const std::string& column) {
  Curve curve;
  curve.runs = static_cast<int>(runs.size());
  curve.band = runs.size() >= 3   ? "mean +- SE"
               : runs.size() == 2 ? "min-max"
                                  : "none";
  std::vector<const std::vector<double>*> xs, ys;
  std::set<double> grid_points;
  bool same_steps = true;
  for (const RunData* run : runs) {
    const std::vector<double>& x = run->metric_column(kStepsColumn);
    for (size_t i = 1; i < x.size(); ++i) {
      if (!(x[i] > x[i - 1])) {
        throw InputError(run->dir +
                         "/metrics.csv: env_steps does not increase "
                         "at data row " +
                         std::to_string(i + 1));
      }
    }
    xs.push_back(&x);
    ys.push_back(&run->metric_column(column));
    same_steps = same_steps && x == *xs.front();
    grid_points.insert(x.begin(), x.end());
  }
  // Seeds of one config normally log at the same steps; otherwise every run
  // is interpolated onto the union of their steps, within the range that
  // every finished run covers: past it the mean would be over fewer seeds and
  // jump. Unfinished runs (shown on request) drop out where they stop.
  std::vector<double> grid;
  if (same_steps && !xs.empty()) {
    grid = *xs.front();
  } else {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    for (size_t r = 0; r < xs.size(); ++r) {
      const std::vector<double>& x = *xs[r];
      if (x.empty()) continue;
      lo = std::max(lo, x.front());
      if (runs[r]->finished()) hi = std::min(hi, x.back());
    }
    for (double g : grid_points) {
      if (g >= lo && g <= hi) grid.push_back(g);
    }
    // Runs that share no stretch of steps: show each where it has data.
    if (grid.empty()) grid.assign(grid_points.begin(), grid_points.end());
  }
  for (double g : grid) {
    std::vector<double> values;
    for (size_t r = 0; r < xs.size(); ++r) {
      const auto& x = *xs[r];
      if (!x.empty() && x.front() <= g && g <= x.back()) {
        values.push_back(interpolate(x, *ys[r], g));
      }
    }
    const double m = mean(values);
    curve.x.push_back(g);
    curve.mean.push_back(m);
    if (curve.band == "mean +- SE") {
      const double se = standard_error(values);
      curve.low.push_back(m - se);
      curve.high.push_back(m + se);
    } else {
      curve.low.push_back(*std::min_element(values.begin(), values.end()));
      curve.high.push_back(*std::max_element(values.begin(), values.end()));
    }
  }
  return curve;
}

// Fills the final-metric statistics of `group` from its finished runs.
void summarise(GroupReport* group) {
  const double nan = std::nan("");
  std::vector<double> values, steps, times;
  for (const RunResult& r : group->runs) {
    values.push_back(r.value);
    steps.push_back(r.env_steps);
    times.push_back(r.wall_time_s);
  }
  if (values.empty()) {
    group->mean = group->standard_error = group->iqm = nan;
    group->iqm_ci = {nan, nan};
    group->mean_env_steps = group->mean_wall_time_s = nan;
    return;
  }
  group->mean = mean(values);
  group->iqm = interquartile_mean(values);
  // One seed says nothing about the spread: no standard error, no interval.
  if (values.size() >= 2) {
    group->standard_error = standard_error(values);
    group->iqm_ci = bootstrap_interval(values, interquartile_mean);
  } else {
    group->standard_error = nan;
    group->iqm_ci = {nan, nan};
  }
  group->mean_env_steps = mean(steps);
  group->mean_wall_time_s = mean(times);
}

std::string join_keys(const std::map<std::string, double>& values) {
  std::string out;
  for (const auto& kv : values) out += (out.empty() ? "" : ", ") + kv.first;
  return out;
}

}  // namespace

bool is_percent_metric(const std::string& name) {
  return name.find("success") != std::string::npos;
}

Report build_report(const std::vector<RunData>& runs,
                    const ReportOptions& options) {
  Report report;
  report.metric = options.metric;
  report.curve_metric = options.curve_metric;
  const std::vector<std::string> labels = key_labels(options.group_by);
  std::vector<std::string> names;
  std::map<std::string, std::vector<const RunData*>> members;
  for (const RunData& run : runs) {
    const std::string name = group_name(run, options.group_by, labels);
    if (members.find(name) == members.end()) names.push_back(name);
    members[name].push_back(&run);
  }
  for (const std::string& name : names) {
    GroupReport group;
    group.name = name;
    group.config = shared_config(members[name]);
    std::vector<const RunData*> curve_runs;
    for (const RunData* run : members[name]) {
      if (!run->finished()) {
        group.unfinished.push_back(run->dir);
        report.warnings.push_back(
            run->dir + ": unfinished (no final_eval.json), left out of the " +
            (options.include_unfinished ? "final-metric statistics"
                                        : "statistics and the curves"));
        if (options.include_unfinished) curve_runs.push_back(run);
        continue;
      }
      const auto it = run->final_eval->find(options.metric);
      if (it == run->final_eval->end()) {
        throw InputError(run->dir + "/final_eval.json has no metric '" +
                         options.metric +
                         "' (available: " + join_keys(*run->final_eval) + ")");
      }
      const auto seed = run->config.find("seed");
      group.runs.push_back(
          {run->dir, seed == run->config.end() ? "" : seed->second, it->second,
           run->last_metric(kStepsColumn), run->training_time_s()});
      curve_runs.push_back(run);
    }
    if (group.runs.empty()) {
      report.warnings.push_back("group '" + name + "' has no finished run");
    }
    summarise(&group);
    group.curve = build_curve(curve_runs, options.curve_metric);
    const auto paper = options.paper.find(name);
    if (paper != options.paper.end()) group.paper = paper->second;
    report.groups.push_back(std::move(group));
  }
  // One paper file may cover several settings (experiments/paper_pp.yaml), so
  // entries of the other settings are expected; only a file of which nothing
  // matches is likely the wrong one.
  std::vector<std::string> unmatched;
  for (const auto& kv : options.paper) {
    if (members.find(kv.first) == members.end()) unmatched.push_back(kv.first);
  }
  if (!options.paper.empty() && unmatched.size() == options.paper.size()) {
    std::string names;
    for (const auto& name : unmatched)
      names += (names.empty() ? "" : ", ") + name;
    report.warnings.push_back(
        "no paper number matches a group (paper file: " + names + ")");
  }
  return report;
}

std::map<std::string, double> read_paper_file(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError("cannot read paper file '" + path + "': " + e.what());
  }
  if (!root.IsMap()) {
    throw InputError(path + ": expected a map of group name -> number");
  }
  std::map<std::string, double> paper;
  for (const auto& kv : root) {
    const std::string name = kv.first.as<std::string>();
    try {
      paper[name] = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(path + ": the value of '" + name + "' is not a number");
    }
  }
  return paper;
}

}  // namespace tarmac
