// The legend panel of replay frames: what discs, rings, arrows and map colours
// mean, and a table of the alive agents with goal, action and its
// probability.
#ifndef TARMAC_VIZ_FRAME_LEGEND_H_
#define TARMAC_VIZ_FRAME_LEGEND_H_

#include <string>
#include <vector>

#include "tarmac/viz/image.h"
#include "tarmac/viz/scene.h"

namespace tarmac::viz {

// The fixed part of the legend, the same in every frame of a replay.
struct FrameLegend {
  std::vector<std::string> action_names;
  const SceneDrawer* scene = nullptr;
  double threshold = 0.1;
  int round = -1;  // drawn round, -1: the replay has no attention
  int rounds = 0;
  int max_agents = 0;  // rows the agent table may need
};

// One row of the agent table.
struct LegendAgentRow {
  int id = 0;
  std::string goal;
  int action = -1;  // -1: none (final state)
  double prob = 0;  // probability of the action taken
};

// Width of the legend column: 372 pixels, 420 when the agent table needs two
// columns (more than 10 agents).
int frame_legend_width(const FrameLegend& legend);

// Draws the legend into the column x .. x + width - 1 from y down (with
// `image` null it only measures) and returns its height; the agent table
// reserves legend.max_agents rows so that all frames have one size.
int draw_frame_legend(Image* image, int x, int y, int width,
                      const FrameLegend& legend,
                      const std::vector<LegendAgentRow>& agents);

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_FRAME_LEGEND_H_
