#include "tarmac/envs/shapes_image.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "tarmac/util/params.h"

namespace tarmac {
namespace {

constexpr int kMinCellSize = 10;

float clip01(double v) {
  return static_cast<float>(std::min(1.0, std::max(0.0, v)));
}

}  // namespace

const char* shape_kind_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kCircle:
      return "circle";
    case ShapeKind::kSquare:
      return "square";
    case ShapeKind::kTriangle:
      return "triangle";
  }
  return "?";
}

const char* shape_color_name(ShapeColor color) {
  switch (color) {
    case ShapeColor::kRed:
      return "red";
    case ShapeColor::kGreen:
      return "green";
    case ShapeColor::kBlue:
      return "blue";
  }
  return "?";
}

const char* shape_size_name(ShapeSize size) {
  return size == ShapeSize::kSmall ? "small" : "big";
}

bool shape_contains(const Shape& shape, double y, double x) {
  const double dy = y - shape.center_y;
  const double dx = x - shape.center_x;
  const double r = shape.radius;
  switch (shape.kind) {
    case ShapeKind::kCircle:
      return dy * dy + dx * dx <= r * r;
    case ShapeKind::kSquare:
      return std::abs(dy) <= r && std::abs(dx) <= r;
    case ShapeKind::kTriangle:
      // Depth below the apex is dy + r; the half-width grows as depth / 2.
      return dy <= r && 2.0 * std::abs(dx) <= dy + r;
  }
  return false;
}

void check_shapes_layout(const ShapesImageLayout& layout) {
  if (layout.size < 1 || layout.cells < 1 || layout.size % layout.cells != 0) {
    throw InputError("shapes image: size " + std::to_string(layout.size) +
                     " must be a positive multiple of the cell count " +
                     std::to_string(layout.cells));
  }
  if (layout.cell_size() < kMinCellSize) {
    throw InputError("shapes image: cells of " +
                     std::to_string(layout.cell_size()) +
                     " px are too small (at least 10 px)");
  }
}

ShapesImage::ShapesImage(const ShapesImageLayout& layout,
                         std::vector<Shape> shapes)
    : layout_(layout), shapes_(std::move(shapes)) {
  check_shapes_layout(layout_);
  const int n = layout_.size;
  labels_.assign(static_cast<size_t>(n) * n, -1);
  rgb_.assign(static_cast<size_t>(n) * n * 3, 0.f);
  for (size_t k = 0; k < shapes_.size(); ++k) {
    const Shape& s = shapes_[k];
    // Only the bounding box can be covered; +-1 absorbs rounding.
    const int r0 = std::max(0, static_cast<int>(s.center_y - s.radius) - 1);
    const int r1 = std::min(n - 1, static_cast<int>(s.center_y + s.radius) + 1);
    const int c0 = std::max(0, static_cast<int>(s.center_x - s.radius) - 1);
    const int c1 = std::min(n - 1, static_cast<int>(s.center_x + s.radius) + 1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        if (!shape_contains(s, r + 0.5, c + 0.5)) continue;
        const size_t p = static_cast<size_t>(r) * n + c;
        labels_[p] = static_cast<int16_t>(k);
        for (int ch = 0; ch < 3; ++ch) rgb_[p * 3 + ch] = s.rgb[ch];
      }
    }
  }
}

int ShapesImage::pixel_count(int index) const {
  return static_cast<int>(
      std::count(labels_.begin(), labels_.end(), static_cast<int16_t>(index)));
}

Shape make_shape(const ShapesImageLayout& layout, int cell_row, int cell_col,
                 ShapeKind kind, ShapeColor color, ShapeSize size,
                 double radius_factor, std::array<float, 3> rgb) {
  Shape s;
  s.cell_row = cell_row;
  s.cell_col = cell_col;
  s.kind = kind;
  s.color = color;
  s.size = size;
  const double cell = layout.cell_size();
  s.center_y = (cell_row + 0.5) * cell;
  s.center_x = (cell_col + 0.5) * cell;
  s.radius =
      (size == ShapeSize::kSmall ? kSmallRadius : kBigRadius) * radius_factor;
  s.rgb = rgb;
  return s;
}

ShapesImage generate_shapes_image(const ShapesImageLayout& layout,
                                  double empty_prob, Rng& rng) {
  check_shapes_layout(layout);
  if (!(empty_prob >= 0 && empty_prob <= 1)) {
    throw InputError("shapes image: empty probability " +
                     std::to_string(empty_prob) + " is not in [0, 1]");
  }
  std::vector<Shape> shapes;
  for (int cr = 0; cr < layout.cells; ++cr) {
    for (int cc = 0; cc < layout.cells; ++cc) {
      if (rng.uniform() < empty_prob) continue;
      const auto kind = static_cast<ShapeKind>(rng.below(kNumShapeKinds));
      const auto color = static_cast<ShapeColor>(rng.below(kNumShapeColors));
      const auto size = static_cast<ShapeSize>(rng.below(kNumShapeSizes));
      const double factor = 1.0 + kRadiusJitter * (2.0 * rng.uniform() - 1.0);
      std::array<float, 3> rgb{};
      for (int ch = 0; ch < 3; ++ch) {
        const double base = ch == static_cast<int>(color) ? 1.0 : 0.0;
        rgb[ch] = clip01(base + kColorJitter * (2.0 * rng.uniform() - 1.0));
      }
      shapes.push_back(
          make_shape(layout, cr, cc, kind, color, size, factor, rgb));
    }
  }
  return ShapesImage(layout, std::move(shapes));
}

}  // namespace tarmac
