// Goals of the SHAPES navigation task: a set of attributes that a shape must
// have, e.g. "red", "blue square" or "small green circle" (TarMAC section
// 5.1). Attributes that a goal does not name match anything.
#ifndef TARMAC_ENVS_SHAPES_GOAL_H_
#define TARMAC_ENVS_SHAPES_GOAL_H_

#include <string>
#include <vector>

#include "tarmac/envs/shapes_image.h"

namespace tarmac {

// One goal; -1 in a field means "any".
struct ShapeGoal {
  int color = -1;  // a ShapeColor value or -1
  int kind = -1;   // a ShapeKind value or -1
  int size = -1;   // a ShapeSize value or -1

  // True if `shape` has every attribute the goal names.
  bool matches(const Shape& shape) const;
  // Canonical text: the named attributes in the order size, colour, shape
  // ("small green circle"), or "any" for a goal naming none.
  std::string to_string() const;
  bool operator==(const ShapeGoal& o) const {
    return color == o.color && kind == o.kind && size == o.size;
  }
};

// Parses one goal: whitespace-separated attribute words (red, green, blue,
// circle, square, triangle, small, big) in any order, at most one of each
// kind. Throws InputError naming `text` for an empty goal, an unknown word or
// two words of the same kind ("red blue").
ShapeGoal parse_shape_goal(const std::string& text);

// Parses a comma-separated list of goals ("red,red,green,blue"); agent i gets
// goal i mod the list's length. Throws InputError naming the bad entry.
std::vector<ShapeGoal> parse_shape_goals(const std::string& text);

// True if some shape of `image` matches `goal`.
bool goal_present(const ShapesImage& image, const ShapeGoal& goal);

// Draws images with generate_shapes_image() from `rng` until every goal in
// `goals` is present, and stores the number of draws in `*draws` (if not
// null); throws std::runtime_error after `max_draws` draws without one.
ShapesImage draw_image_with_goals(const ShapesImageLayout& layout,
                                  double empty_prob,
                                  const std::vector<ShapeGoal>& goals,
                                  int max_draws, Rng& rng, int* draws);

}  // namespace tarmac

#endif  // TARMAC_ENVS_SHAPES_GOAL_H_
