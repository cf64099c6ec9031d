#include "tarmac/eval/report_output.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "tarmac/eval/report_plots.h"
#include "tarmac/util/file_io.h"
#include "tarmac/util/params.h"
#include "tarmac/viz/ticks.h"

namespace tarmac {
namespace {

namespace fs = std::filesystem;

// A metric value for the table: % with one decimal for success metrics, four
// significant digits otherwise, "-" when unknown.
std::string format_value(double v, bool percent) {
  if (!std::isfinite(v)) return "-";
  return percent ? fmt::format("{:.1f}", 100 * v) : fmt::format("{:.4g}", v);
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds)) return "-";
  if (seconds < 120) return fmt::format("{:.0f} s", seconds);
  if (seconds < 7200) return fmt::format("{:.1f} min", seconds / 60);
  return fmt::format("{:.1f} h", seconds / 3600);
}

// "s4: 99.4, s5: 95.9" (the directory name stands in for a missing seed).
std::string per_seed(const GroupReport& group, bool percent) {
  std::string out;
  for (const RunResult& run : group.runs) {
    const std::string label = run.seed.empty()
                                  ? fs::path(run.dir).filename().string()
                                  : "s" + run.seed;
    out += (out.empty() ? "" : ", ") + label + ": " +
           format_value(run.value, percent);
  }
  return out.empty() ? "-" : out;
}

}  // namespace

std::string report_markdown(const Report& report) {
  const bool percent = is_percent_metric(report.metric);
  bool any_paper = false;
  for (const auto& g : report.groups) any_paper = any_paper || g.paper;
  const std::string unit = percent ? " (%)" : "";
  std::string md = "# Report: " + report.metric + "\n\n";
  md += "| config | n | " + report.metric + unit +
        ", mean ± SE | IQM [95% CI] | per seed | env steps | time |" +
        (any_paper ? " paper" + unit + " |" : "") + "\n";
  md += std::string("|---|---|---|---|---|---|---|") +
        (any_paper ? "---|" : "") + "\n";
  for (const GroupReport& g : report.groups) {
    std::string n = std::to_string(g.runs.size());
    if (!g.unfinished.empty()) {
      n += fmt::format(" (+{} unfinished)", g.unfinished.size());
    }
    std::string mean_se = format_value(g.mean, percent);
    if (std::isfinite(g.standard_error)) {
      mean_se += " ± " + format_value(g.standard_error, percent);
    }
    std::string iqm = format_value(g.iqm, percent);
    if (std::isfinite(g.iqm_ci.low)) {
      iqm += " [" + format_value(g.iqm_ci.low, percent) + ", " +
             format_value(g.iqm_ci.high, percent) + "]";
    }
    const std::string steps = std::isfinite(g.mean_env_steps)
                                  ? viz::format_si(g.mean_env_steps)
                                  : "-";
    md += "| " + g.name + " | " + n + " | " + mean_se + " | " + iqm + " | " +
          per_seed(g, percent) + " | " + steps + " | " +
          format_duration(g.mean_wall_time_s) + " |";
    if (any_paper)
      md += " " + (g.paper ? fmt::format("{}", *g.paper) : "-") + " |";
    md += "\n";
  }
  md +=
      "\nn counts finished runs (with final_eval.json); env steps and time "
      "are means over them (time: wall-clock training time); a single run "
      "has no SE or interval.\n";
  md += "\nLearning curves (curves.png): " + report.curve_metric +
        " against env_steps; lines are the mean over seeds, bands mean ± SE "
        "for 3 or more seeds and min-max for 2.\n";
  if (!report.warnings.empty()) {
    md += "\n## Warnings\n\n";
    for (const auto& w : report.warnings) md += "- " + w + "\n";
  }
  return md;
}

nlohmann::ordered_json report_json(const Report& report) {
  nlohmann::ordered_json j;
  j["metric"] = report.metric;
  j["curve_metric"] = report.curve_metric;
  j["groups"] = nlohmann::ordered_json::array();
  for (const GroupReport& g : report.groups) {
    nlohmann::ordered_json group;
    group["name"] = g.name;
    group["n"] = g.runs.size();
    group["mean"] = g.mean;
    group["standard_error"] = g.standard_error;
    group["iqm"] = g.iqm;
    group["iqm_ci95"] = {g.iqm_ci.low, g.iqm_ci.high};
    group["mean_env_steps"] = g.mean_env_steps;
    group["mean_wall_time_s"] = g.mean_wall_time_s;
    group["paper"] =
        g.paper ? nlohmann::ordered_json(*g.paper) : nlohmann::ordered_json();
    group["runs"] = nlohmann::ordered_json::array();
    for (const RunResult& r : g.runs) {
      group["runs"].push_back({{"dir", r.dir},
                               {"seed", r.seed},
                               {"value", r.value},
                               {"env_steps", r.env_steps},
                               {"wall_time_s", r.wall_time_s}});
    }
    group["unfinished"] = g.unfinished;
    group["config"] = g.config;
    group["curve"] = {{"runs", g.curve.runs},   {"band", g.curve.band},
                      {"env_steps", g.curve.x}, {"mean", g.curve.mean},
                      {"low", g.curve.low},     {"high", g.curve.high}};
    j["groups"].push_back(group);
  }
  j["warnings"] = report.warnings;
  return j;
}

std::vector<std::string> write_report(const Report& report,
                                      const std::string& out_dir,
                                      const ReportFiles& files) {
  // Figures first: a figure that cannot be drawn (e.g. an ambiguous xy plot)
  // stops the command before anything is written.
  const viz::Image curves = render_curves(report, files.width, files.height);
  std::optional<viz::Image> xy;
  if (!files.xy_x_key.empty()) {
    xy = render_xy(report, files.xy_x_key, files.xy_line_key, files.width,
                   files.height);
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir)) {
    throw InputError("cannot create output directory '" + out_dir + "'");
  }
  const std::string dir = (fs::path(out_dir) / "").string();
  std::vector<std::string> written = {dir + "report.md", dir + "report.json",
                                      dir + "curves.png"};
  write_text_file(written[0], report_markdown(report));
  write_text_file(written[1], report_json(report).dump(2) + "\n");
  curves.write_png(written[2]);
  if (xy) {
    written.push_back(dir + "xy.png");
    xy->write_png(written.back());
  }
  return written;
}

}  // namespace tarmac
