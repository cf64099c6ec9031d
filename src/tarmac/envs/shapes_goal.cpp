#include "tarmac/envs/shapes_goal.h"

#include <sstream>
#include <stdexcept>

#include "tarmac/util/params.h"

namespace tarmac {

bool ShapeGoal::matches(const Shape& shape) const {
  return (color < 0 || color == static_cast<int>(shape.color)) &&
         (kind < 0 || kind == static_cast<int>(shape.kind)) &&
         (size < 0 || size == static_cast<int>(shape.size));
}

std::string ShapeGoal::to_string() const {
  std::string out;
  auto add = [&out](const char* word) {
    if (!out.empty()) out += ' ';
    out += word;
  };
  if (size >= 0) add(shape_size_name(static_cast<ShapeSize>(size)));
  if (color >= 0) add(shape_color_name(static_cast<ShapeColor>(color)));
  if (kind >= 0) add(shape_kind_name(static_cast<ShapeKind>(kind)));
  return out.empty() ? "any" : out;
}

ShapeGoal parse_shape_goal(const std::string& text) {
  ShapeGoal goal;
  std::istringstream words(text);
  std::string word;
  bool any_word = false;
  auto set = [&text](int* field, int value, const char* what) {
    if (*field >= 0) {
      throw InputError("goal '" + text + "' names more than one " + what);
    }
    *field = value;
  };
  while (words >> word) {
    any_word = true;
    bool known = false;
    for (int v = 0; v < kNumShapeColors && !known; ++v) {
      if (word == shape_color_name(static_cast<ShapeColor>(v))) {
        set(&goal.color, v, "colour");
        known = true;
      }
    }
    for (int v = 0; v < kNumShapeKinds && !known; ++v) {
      if (word == shape_kind_name(static_cast<ShapeKind>(v))) {
        set(&goal.kind, v, "shape");
        known = true;
      }
    }
    for (int v = 0; v < kNumShapeSizes && !known; ++v) {
      if (word == shape_size_name(static_cast<ShapeSize>(v))) {
        set(&goal.size, v, "size");
        known = true;
      }
    }
    if (!known) {
      throw InputError("goal '" + text + "': unknown attribute '" + word +
                       "' (known: red green blue circle square triangle "
                       "small big)");
    }
  }
  if (!any_word) {
    throw InputError("goal '" + text + "' names no attribute");
  }
  return goal;
}

std::vector<ShapeGoal> parse_shape_goals(const std::string& text) {
  std::vector<ShapeGoal> goals;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    const std::string entry = text.substr(
        begin, comma == std::string::npos ? std::string::npos : comma - begin);
    goals.push_back(parse_shape_goal(entry));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return goals;
}

bool goal_present(const ShapesImage& image, const ShapeGoal& goal) {
  for (const Shape& s : image.shapes()) {
    if (goal.matches(s)) return true;
  }
  return false;
}

ShapesImage draw_image_with_goals(const ShapesImageLayout& layout,
                                  double empty_prob,
                                  const std::vector<ShapeGoal>& goals,
                                  int max_draws, Rng& rng, int* draws) {
  for (int k = 1; k <= max_draws; ++k) {
    ShapesImage image = generate_shapes_image(layout, empty_prob, rng);
    bool solvable = true;
    for (size_t g = 0; g < goals.size() && solvable; ++g)
      solvable = goal_present(image, goals[g]);
    if (solvable) {
      if (draws != nullptr) *draws = k;
      return image;
    }
  }
  throw std::runtime_error("shapes: no image with every goal present in " +
                           std::to_string(max_draws) + " draws");
}

}  // namespace tarmac
