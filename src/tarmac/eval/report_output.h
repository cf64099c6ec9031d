// Written forms of an experiment report: a Markdown table for people, JSON
// for scripts, and the files of `tarmac report --out DIR`.
#ifndef TARMAC_EVAL_REPORT_OUTPUT_H_
#define TARMAC_EVAL_REPORT_OUTPUT_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tarmac/eval/report.h"

namespace tarmac {

// What to write besides report.md and report.json.
struct ReportFiles {
  int width = 1200;  // size of the PNG figures
  int height = 800;
  // Config keys of the xy.png figure (x axis, one line per value); empty:
  // no xy.png.
  std::string xy_x_key;
  std::string xy_line_key;
};

// The report as Markdown: one table row per group (config, n, mean +- SE,
// IQM [95% CI], per-seed values, env steps, wall time, and the paper's number
// when there is one), success metrics in %, then the warnings.
std::string report_markdown(const Report& report);

// The report as JSON: metric names, every group's statistics, runs, shared
// config and curve (raw metric values, not %), and the warnings; NaN becomes
// null.
nlohmann::ordered_json report_json(const Report& report);

// Writes report.md, report.json, curves.png and, when requested, xy.png into
// `out_dir` (created if needed); returns the paths written. Throws InputError
// naming the file that cannot be written.
std::vector<std::string> write_report(const Report& report,
                                      const std::string& out_dir,
                                      const ReportFiles& files);

}  // namespace tarmac

#endif  // TARMAC_EVAL_REPORT_OUTPUT_H_
