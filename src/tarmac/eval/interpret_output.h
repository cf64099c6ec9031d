// `tarmac analyze`: writes each interpretation figure (paper Figure 4) as a
// PNG plus the numbers behind it as JSON.
#ifndef TARMAC_EVAL_INTERPRET_OUTPUT_H_
#define TARMAC_EVAL_INTERPRET_OUTPUT_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tarmac/eval/interpret.h"

namespace tarmac {

// Figure names: brake_heatmap (4a), attention_heatmap (4b),
// active_vs_attended (4c).
std::vector<std::string> interpretation_figure_names();

// Throws InputError naming every figure of `tarmac analyze` (these, "all",
// shapes_strip and pp_attention) unless `name` is one of these or "all".
void check_interpretation_figure(const std::string& name);

// Creates `out_dir` (InputError if it cannot) and returns OUT_DIR/NAME, the
// path of a figure's files without their extension.
std::string figure_base_path(const std::string& out_dir,
                             const std::string& name);

// `v` as JSON, null when it is not finite (JSON has no NaN).
nlohmann::ordered_json json_number(double v);

// The numbers behind figure `name` as one JSON object: per-cell means and
// counts for the heatmaps; per-step mean curves, and the Spearman values at
// every shift (pooled and between mean curves, with the paper's values) for
// active_vs_attended.
std::string interpretation_json(const Interpretation& data,
                                const std::string& name);

// Writes OUT_DIR/NAME.png and OUT_DIR/NAME.json for figure `name`, or for
// every figure with "all" (active_vs_attended adds
// active_vs_attended_shift.png); creates OUT_DIR. Returns the paths written.
// Throws InputError for an unknown figure or replays that lack what it needs.
std::vector<std::string> write_interpretation(const Interpretation& data,
                                              const std::string& name,
                                              const std::string& out_dir);

}  // namespace tarmac

#endif  // TARMAC_EVAL_INTERPRET_OUTPUT_H_
