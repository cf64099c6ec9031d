// Frames of a replay (`tarmac render`): the map drawn by the environment's
// SceneDrawer, the agents with ids, goals and actions, the step's attention as
// arrows from sender to receiver (width and opacity follow the weight; only
// weights above a threshold; self-attention is not drawn), a title bar with
// the step, active agents, collisions so far and the episode's outcome, and a
// legend with a table of the alive agents.
#ifndef TARMAC_VIZ_REPLAY_FRAME_H_
#define TARMAC_VIZ_REPLAY_FRAME_H_

#include <memory>
#include <string>

#include "tarmac/eval/replay.h"
#include "tarmac/viz/frame_legend.h"
#include "tarmac/viz/image.h"
#include "tarmac/viz/scene.h"

namespace tarmac::viz {

// How frames are drawn.
struct FrameOptions {
  double threshold = 0.1;  // arrows only for weights > threshold
  int round = -1;  // communication round whose weights are drawn (-1: last)
  int cell = 0;    // pixels per grid cell; 0: default_cell_size()
};

// Draws the frames of one replay (which must outlive the renderer).
class ReplayRenderer {
 public:
  // Throws InputError for an environment without a SceneDrawer, a round the
  // replay does not have, or a cell size outside 8..256.
  ReplayRenderer(const Replay& replay, const FrameOptions& options);

  // One frame per step plus the state after the last step.
  int frame_count() const { return static_cast<int>(replay_.steps.size()) + 1; }
  // Size of every frame.
  int width() const { return width_; }
  int height() const { return height_; }
  // Where the map's cells are in a frame.
  const GridFrame& grid() const { return grid_; }
  // The round drawn (-1 when the replay has no attention).
  int round() const { return round_; }

  // Frame `index` in 0..frame_count() - 1: the agents where they decided at
  // step `index` with that step's actions and attention, or, for the last
  // index, where they ended.
  Image frame(int index) const;

 private:
  FrameLegend legend() const;
  std::string title_text() const;
  void draw_title(Image& image, int index) const;
  void draw_agents(Image& image, int index) const;

  const Replay& replay_;
  FrameOptions options_;
  std::unique_ptr<SceneDrawer> scene_;
  GridFrame grid_;
  int round_ = -1;
  int legend_x_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_REPLAY_FRAME_H_
