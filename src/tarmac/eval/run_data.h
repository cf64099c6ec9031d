// Reading a finished or unfinished training run directory (as written by
// `tarmac train --out DIR`): its resolved config, its metrics log and, once
// training has finished, its final evaluation.
#ifndef TARMAC_EVAL_RUN_DATA_H_
#define TARMAC_EVAL_RUN_DATA_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tarmac {

struct RunData {
  // The directory as given.
  std::string dir;
  // config.yaml flattened to "section.key" -> value text ("seed", "env.name",
  // "model.rounds", ...), with the keys it lacks (options added after the run)
  // at their defaults; empty when the run has no config.yaml.
  std::map<std::string, std::string> config;
  // The columns of metrics.csv in file order, and their values row by row.
  std::vector<std::string> columns;
  std::map<std::string, std::vector<double>> metrics;
  // The numeric entries of final_eval.json; absent while the run is
  // unfinished.
  std::optional<std::map<std::string, double>> final_eval;

  bool finished() const { return final_eval.has_value(); }
  // The metrics.csv column `name`; throws InputError naming the file and the
  // available columns when there is none.
  const std::vector<double>& metric_column(const std::string& name) const;
  // The last value of column `name`, or NaN when the column is missing or
  // empty.
  double last_metric(const std::string& name) const;
  // The run's training time in seconds from the wall_time_s column: its last
  // value, plus the value before every fall of the column (logs of resumed
  // runs written before resumes kept the clock restarted it from 0); NaN
  // when the column is missing or empty.
  double training_time_s() const;
  // The config value of `key`; throws InputError naming config.yaml (or its
  // absence) when the key is missing.
  const std::string& config_value(const std::string& key) const;
};

// Loads the run in `dir`. Throws InputError naming the path when the
// directory or its metrics.csv is missing, or when metrics.csv, config.yaml or
// final_eval.json is malformed.
RunData load_run(const std::string& dir);

// The default group name of a run: the name of the parent directory when the
// run directory is called seed_<k> (the `tarmac sweep` layout
// OUT/NAME/seed_<k>), otherwise the run directory's own name.
std::string default_group_name(const std::string& dir);

}  // namespace tarmac

#endif  // TARMAC_EVAL_RUN_DATA_H_
