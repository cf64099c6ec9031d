// Procedural SHAPES images (Andreas et al. 2016, as used by TarMAC section
// 5.1): a black square image divided into a grid of square cells, each empty
// or holding one coloured shape centred in it.
//
// Geometry. Pixel (row r, col c) covers [r, r + 1) x [c, c + 1) and is
// sampled at its centre (r + 0.5, c + 0.5): it belongs to a shape exactly when
// that point is inside the shape (closed boundary; no anti-aliasing), so the
// label map and the colours always agree. A shape of radius R centred on
// (y0, x0) is
//   circle:   (y - y0)^2 + (x - x0)^2 <= R^2;
//   square:   |y - y0| <= R and |x - x0| <= R (side 2R);
//   triangle: apex (y0 - R, x0) and base corners (y0 + R, x0 -+ R), pointing
//             up, i.e. the triangle inscribed in the square's bounding box.
// R is 2.5 px (small) or 3.75 px (big) times U[0.9, 1.1]; with 10 px cells a
// shape never leaves its cell.
//
// Colours are the pure channel (red (1, 0, 0), green, blue) plus an
// independent U[-0.2, 0.2] jitter per channel, clipped to [0, 1], drawn once
// per shape.
//
// Generation draws, cell by cell in row-major order: u < empty_prob (empty);
// otherwise shape below(3), colour below(3), size below(2), the radius factor
// and the three channel jitters, all from the tarmac Rng (xoshiro256** with
// its own uniform()), so images are identical on every platform.
#ifndef TARMAC_ENVS_SHAPES_IMAGE_H_
#define TARMAC_ENVS_SHAPES_IMAGE_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tarmac/util/rng.h"

namespace tarmac {

enum class ShapeKind : int8_t { kCircle = 0, kSquare = 1, kTriangle = 2 };
enum class ShapeColor : int8_t { kRed = 0, kGreen = 1, kBlue = 2 };
enum class ShapeSize : int8_t { kSmall = 0, kBig = 1 };

inline constexpr int kNumShapeKinds = 3;
inline constexpr int kNumShapeColors = 3;
inline constexpr int kNumShapeSizes = 2;
inline constexpr double kSmallRadius = 2.5;
inline constexpr double kBigRadius = 3.75;
inline constexpr double kRadiusJitter = 0.1;  // radius factor in [0.9, 1.1]
inline constexpr double kColorJitter = 0.2;   // per-channel +-0.2

// Lower-case names ("circle", "red", "small"), as used in goal strings.
const char* shape_kind_name(ShapeKind kind);
const char* shape_color_name(ShapeColor color);
const char* shape_size_name(ShapeSize size);

// One shape of an image.
struct Shape {
  int cell_row = 0;  // grid cell holding the shape
  int cell_col = 0;
  ShapeKind kind = ShapeKind::kCircle;
  ShapeColor color = ShapeColor::kRed;
  ShapeSize size = ShapeSize::kSmall;
  double center_y = 0;  // continuous pixel coordinates (see the file comment)
  double center_x = 0;
  double radius = 0;
  std::array<float, 3> rgb{};  // RGB in [0, 1]
};

// True if the point (y, x) lies inside `shape` (closed boundary).
bool shape_contains(const Shape& shape, double y, double x);

// Layout of an image: `size` x `size` pixels in a `cells` x `cells` grid.
struct ShapesImageLayout {
  int size = 30;
  int cells = 3;
  // Side of one cell in pixels; size must be a multiple of cells.
  int cell_size() const { return size / cells; }
};

// Throws InputError unless `layout` has size >= 1, cells >= 1, size a
// multiple of cells and cells of at least 10 px (so that big shapes fit).
void check_shapes_layout(const ShapesImageLayout& layout);

// A rasterised image with its shapes and per-pixel shape labels.
class ShapesImage {
 public:
  ShapesImage() = default;
  // Rasterises `shapes` on a black `layout.size` square image; later shapes
  // are drawn over earlier ones where they overlap (generated shapes never
  // do). Throws InputError for a bad layout.
  ShapesImage(const ShapesImageLayout& layout, std::vector<Shape> shapes);

  const ShapesImageLayout& layout() const { return layout_; }
  int size() const { return layout_.size; }
  const std::vector<Shape>& shapes() const { return shapes_; }
  // Index into shapes() of the shape covering pixel (row, col), or -1 for the
  // background; (row, col) must lie inside the image.
  int label(int row, int col) const {
    return labels_[static_cast<size_t>(row) * layout_.size + col];
  }
  // Channel `ch` (0 red, 1 green, 2 blue) of pixel (row, col), in [0, 1].
  float pixel(int row, int col, int ch) const {
    return rgb_[(static_cast<size_t>(row) * layout_.size + col) * 3 + ch];
  }
  // All pixels, [row][col][channel].
  const std::vector<float>& rgb() const { return rgb_; }
  // Number of pixels covered by shape `index`.
  int pixel_count(int index) const;

 private:
  ShapesImageLayout layout_;
  std::vector<Shape> shapes_;
  std::vector<int16_t> labels_;  // [row][col]
  std::vector<float> rgb_;       // [row][col][3]
};

// The shape centred in cell (cell_row, cell_col) of `layout` with the given
// attributes, radius factor in [0.9, 1.1] and RGB; no randomness, for tests
// and hand-made scenes.
Shape make_shape(const ShapesImageLayout& layout, int cell_row, int cell_col,
                 ShapeKind kind, ShapeColor color, ShapeSize size,
                 double radius_factor, std::array<float, 3> rgb);

// Draws a random image: each cell is empty with probability `empty_prob`,
// otherwise holds a uniformly random shape, colour and size (see the file
// comment for the order of draws). Throws InputError for a bad layout or an
// empty_prob outside [0, 1].
ShapesImage generate_shapes_image(const ShapesImageLayout& layout,
                                  double empty_prob, Rng& rng);

}  // namespace tarmac

#endif  // TARMAC_ENVS_SHAPES_IMAGE_H_
