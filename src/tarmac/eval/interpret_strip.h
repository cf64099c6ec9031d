// Paper Figure 2 (SHAPES, section 5.1): a strip of frames of one episode
// showing where the agents are and whom they attend to, drawn from a replay,
// plus the numbers behind the drawing.
#ifndef TARMAC_EVAL_INTERPRET_STRIP_H_
#define TARMAC_EVAL_INTERPRET_STRIP_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tarmac/eval/replay.h"
#include "tarmac/viz/image.h"

namespace tarmac {

// Name of the figure in `tarmac analyze --figure`.
inline constexpr char kShapesStripFigure[] = "shapes_strip";

// What the strip shows.
struct StripOptions {
  int frames = 5;          // panels, at evenly spaced decision steps
  int round = -1;          // communication round drawn (-1: the last)
  double threshold = 0.1;  // arrows only for weights above it
  int cell = 10;           // pixels per image pixel
};

// Decision steps shown by `frames` panels of an episode of `steps` steps:
// round(k * (steps - 1) / (frames - 1)) for k = 0 .. frames - 1 ({0} for one
// frame; every step when there are at most `frames`).
std::vector<int> strip_steps(int steps, int frames);

// Index into `replays` of the episode to draw: the first successful one with
// `agents` agent slots, else the first with that many slots; throws
// InputError when none has them or the replays are not of SHAPES.
int pick_strip_episode(const std::vector<Replay>& replays, int agents);

// The numbers behind the strip: episode, seed, outcome, the steps shown and
// for each panel every agent's position, goal, on-goal flag, gate and the
// attention matrix of the drawn round ([receiver][sender] over
// attention_ids).
nlohmann::json shapes_strip_json(const Replay& replay,
                                 const StripOptions& options);

// The strip: one panel per step of strip_steps(), each the episode's image
// with the agents (disc with id, goal below) and arrows sender -> receiver
// for weights > threshold (width and opacity follow the weight), captioned
// with the step; a title with the outcome and a key of agent goals below.
// Throws InputError for a round the replay does not have or a cell size
// outside 4..64.
viz::Image render_shapes_strip(const Replay& replay,
                               const StripOptions& options);

}  // namespace tarmac

#endif  // TARMAC_EVAL_INTERPRET_STRIP_H_
