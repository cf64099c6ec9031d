// `tarmac report RUN_DIRS... --out DIR`: aggregates finished training runs
// over seeds into report.md, report.json and curves.png (and xy.png).
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "tarmac/eval/report.h"
#include "tarmac/eval/report_output.h"
#include "tarmac/eval/run_data.h"
#include "tarmac/util/params.h"

namespace tarmac::cli {
namespace {

// Splits "a,b,c" into its non-empty parts.
std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report",
      "Aggregate runs over seeds: report.md, report.json, curves.png");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto options = std::make_shared<ReportOptions>();
  auto files = std::make_shared<ReportFiles>();
  auto group_by = std::make_shared<std::string>();
  auto paper_file = std::make_shared<std::string>();
  auto xy = std::make_shared<std::string>();
  cmd->add_option("run_dirs", *dirs,
                  "run directories (from `tarmac train --out`; a sweep's "
                  "OUT/NAME/seed_K)")
      ->required();
  cmd->add_option("--out", *out, "directory for the report files")->required();
  cmd->add_option("--metric", options->metric,
                  "final_eval.json entry summarised over seeds")
      ->capture_default_str();
  cmd->add_option("--curve-metric", options->curve_metric,
                  "metrics.csv column plotted against env_steps")
      ->capture_default_str();
  cmd->add_option("--group-by", *group_by,
                  "config keys naming the groups, e.g. model.comm,model.rounds "
                  "(default: directory name; NAME for NAME/seed_K)");
  cmd->add_flag("--include-unfinished", options->include_unfinished,
                "let runs without final_eval.json into the curves");
  cmd->add_option("--paper-file", *paper_file,
                  "YAML map of group name -> published number (in % for "
                  "success metrics), shown as a column");
  cmd->add_option("--xy-plot", *xy,
                  "X_KEY,LINE_KEY: write xy.png, the final metric against "
                  "config X_KEY with one line per LINE_KEY value");
  cmd->add_option("--width", files->width, "figure width in pixels")
      ->check(CLI::Range(320, 10000))
      ->capture_default_str();
  cmd->add_option("--height", files->height, "figure height in pixels")
      ->check(CLI::Range(240, 10000))
      ->capture_default_str();
  cmd->callback([=] {
    options->group_by = split_commas(*group_by);
    if (!paper_file->empty()) options->paper = read_paper_file(*paper_file);
    if (!xy->empty()) {
      const std::vector<std::string> keys = split_commas(*xy);
      if (keys.size() != 2) {
        throw InputError(
            "--xy-plot takes two config keys X_KEY,LINE_KEY, got '" + *xy +
            "'");
      }
      files->xy_x_key = keys[0];
      files->xy_line_key = keys[1];
    }
    std::vector<RunData> runs;
    for (const auto& dir : *dirs) runs.push_back(load_run(dir));
    const Report report = build_report(runs, *options);
    for (const auto& warning : report.warnings) {
      std::fprintf(stderr, "warning: %s\n", warning.c_str());
    }
    const std::vector<std::string> written = write_report(report, *out, *files);
    std::printf("%s", report_markdown(report).c_str());
    for (const auto& path : written) {
      std::fprintf(stderr, "[report] wrote %s\n", path.c_str());
    }
  });
}

}  // namespace tarmac::cli
