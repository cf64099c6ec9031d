// The interpretation figures (paper Figure 4) as images: heatmaps of the
// brake probability and of the attention received per grid cell over the
// environment's map (4a, 4b), and the active / attended agent counts over
// time with their rank correlation at time shifts (4c).
#ifndef TARMAC_EVAL_INTERPRET_PLOTS_H_
#define TARMAC_EVAL_INTERPRET_PLOTS_H_

#include "tarmac/eval/interpret.h"
#include "tarmac/viz/image.h"

namespace tarmac {

// Figure 4a: mean brake probability per cell (InputError if the environment
// has no "brake" action or no replay was added).
viz::Image render_brake_heatmap(const Interpretation& data);

// Figure 4b: mean attention received per cell (InputError without attention).
viz::Image render_attention_heatmap(const Interpretation& data);

// Figure 4c: mean number of active and of attended agents at each step (+-
// standard error over episodes), Spearman values in the note.
viz::Image render_active_vs_attended(const Interpretation& data);

// Figure 4c's correlation against the time shift 0..max_shift: pooled over
// (episode, t) pairs, over those with at least 2 active agents, and between
// the mean curves.
viz::Image render_shift_correlation(const Interpretation& data);

}  // namespace tarmac

#endif  // TARMAC_EVAL_INTERPRET_PLOTS_H_
