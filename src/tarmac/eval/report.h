// Aggregation of training runs into an experiment report (`tarmac report`):
// runs are grouped by config name, and each group gets the mean and standard
// error over seeds, the interquartile mean with a bootstrap 95% confidence
// interval of a final evaluation metric, and a learning curve averaged over
// seeds.
#ifndef TARMAC_EVAL_REPORT_H_
#define TARMAC_EVAL_REPORT_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tarmac/eval/run_data.h"
#include "tarmac/eval/stats.h"

namespace tarmac {

struct ReportOptions {
  // Config keys whose values name the groups ("model.comm", ...); empty:
  // group by directory name (see default_group_name).
  std::vector<std::string> group_by;
  // The final_eval.json entry summarised over seeds.
  std::string metric = "success_rate";
  // The metrics.csv column plotted against env_steps.
  std::string curve_metric = "success_rate";
  // Whether unfinished runs (no final_eval.json) contribute to the curves.
  bool include_unfinished = false;
  // Published numbers by group name, in % for success metrics. Entries that
  // match no group are ignored (one file may cover several settings); a warning
  // is raised only when none matches.
  std::map<std::string, double> paper;
};

// One finished run of a group.
struct RunResult {
  std::string dir;
  std::string seed;        // config `seed`, or "" when the run has no config
  double value = 0;        // the report metric
  double env_steps = 0;    // last env_steps of metrics.csv (NaN if missing)
  double wall_time_s = 0;  // RunData::training_time_s() (NaN if missing)
};

// A group's learning curve on a common env_steps grid: the steps every
// finished run covers (all the logged steps when the runs share none), so the
// mean does not jump where a seed ends; an unfinished run shown on request
// drops out where it stops. The band is mean +- standard error when the group
// has at least 3 curves, the min..max range otherwise.
struct Curve {
  std::vector<double> x;
  std::vector<double> mean;
  std::vector<double> low;
  std::vector<double> high;
  int runs = 0;      // curves averaged
  std::string band;  // "mean +- SE", "min-max" or "none" (a single run)
};

struct GroupReport {
  std::string name;
  // Config values shared by every run of the group.
  std::map<std::string, std::string> config;
  std::vector<RunResult> runs;          // finished runs
  std::vector<std::string> unfinished;  // directories of unfinished runs
  // Statistics of the finished runs' metric: NaN without finished runs, and
  // the standard error and interval also with a single one.
  double mean = 0;
  double standard_error = 0;
  double iqm = 0;
  Interval iqm_ci;  // percentile bootstrap, 95%
  double mean_env_steps = 0;
  double mean_wall_time_s = 0;
  std::optional<double> paper;
  Curve curve;
};

struct Report {
  std::string metric;
  std::string curve_metric;
  std::vector<GroupReport> groups;  // in order of first appearance
  std::vector<std::string> warnings;
};

// True for metrics reported in percent (names containing "success").
bool is_percent_metric(const std::string& name);

// Groups `runs` and computes every statistic and curve of the report. Throws
// InputError when a finished run lacks the metric (naming the available
// ones), a run lacks a group-by key or curve column, or env_steps does not
// increase.
Report build_report(const std::vector<RunData>& runs,
                    const ReportOptions& options);

// Reads a YAML map of group name -> published number; throws InputError
// naming the file for anything else.
std::map<std::string, double> read_paper_file(const std::string& path);

}  // namespace tarmac

#endif  // TARMAC_EVAL_REPORT_H_
