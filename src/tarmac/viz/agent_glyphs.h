// How replay frames draw agents and attention, shared by the map and its
// legend: a disc per agent in the agent's colour with its id, a ring whose
// colour and width show the action taken, and curved arrows from sender to
// receiver whose width and opacity grow with the attention weight.
#ifndef TARMAC_VIZ_AGENT_GLYPHS_H_
#define TARMAC_VIZ_AGENT_GLYPHS_H_

#include <string>
#include <vector>

#include "tarmac/viz/image.h"

namespace tarmac::viz {

// Colour of attention arrows (at full weight the shaft is exactly this).
inline constexpr Color kAttentionColor{88, 28, 160, 255};

// Fill colour of agent `id` (10 colours, cycling; no pure red or green,
// which mark actions and collisions).
Color agent_color(int id);

// Ring colour of action `action` (0 dark grey, 1 red, then blue, orange,
// purple); -1 (no action, e.g. the final state) is light grey.
Color action_color(int action);

// Draws agent `id` as a disc of `radius` centred on `c`, ringed in the colour
// of `action` (a thin ring for action 0 and none, a thick one otherwise), with
// the id in white at font `scale`.
void draw_agent(Image& image, Point c, double radius, int id, int action,
                int scale);

// The curve an attention arrow from a disc at `from` to a disc at `to`
// follows: a quadratic Bezier bent to the right of the direction of travel
// (so that the arrows of a pair attending to each other do not overlap),
// trimmed by `trim` pixels at both ends; empty if nothing is left.
std::vector<Point> attention_arrow_path(Point from, Point to, double trim);

// Draws the attention arrow of `weight` in [0, 1] along `path`; `scale` (1 at
// 40-pixel cells) scales its width. At weight 1 it is opaque.
void draw_attention_arrow(Image& image, const std::vector<Point>& path,
                          double weight, double scale);

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_AGENT_GLYPHS_H_
