// Metrics of a run, written as CSV (metrics.csv) and JSON lines (metrics.jsonl)
// with the same columns. The first column is `update`; on resume, rows after
// the checkpoint's update are dropped so that a resumed run ends with exactly
// the rows of an uninterrupted one.
#ifndef TARMAC_TRAIN_METRICS_LOG_H_
#define TARMAC_TRAIN_METRICS_LOG_H_

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace tarmac {

class MetricsLog {
 public:
  // Opens the logs in `dir` with the given column names (first must be
  // "update"). With `resume`, keeps the rows whose update is <= `resume_update`
  // and appends after them; otherwise starts fresh files.
  MetricsLog(const std::string& dir, std::vector<std::string> columns,
             bool resume, int64_t resume_update);

  // Appends one row (values in column order) to both files and flushes them.
  void write(const std::vector<double>& values);

  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::vector<std::string> columns_;
  std::ofstream csv_, jsonl_;
};

// Formats a double compactly and exactly enough to round-trip as printed
// (%.9g).
std::string format_number(double v);

}  // namespace tarmac

#endif  // TARMAC_TRAIN_METRICS_LOG_H_
