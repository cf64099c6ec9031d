// An RGBA8 raster canvas with anti-aliased vector drawing (lines, polylines,
// polygons, circles, arrows) and PNG output, used for plots and replays.
//
// Coordinates are in pixels with pixel (i, j) centred on the point (i, j):
// it covers [i - 0.5, i + 0.5) x [j - 0.5, j + 0.5), x to the right and y
// down. Shapes are rasterised with 4 x 4 supersampling; each drawing call
// blends its colour once per pixel with the shape's coverage, so overlapping
// parts of one translucent shape are not darkened twice.
#ifndef TARMAC_VIZ_IMAGE_H_
#define TARMAC_VIZ_IMAGE_H_

#include <cstdint>
#include <string>
#include <vector>

namespace tarmac::viz {

// A colour with straight (not premultiplied) alpha; a = 255 is opaque.
struct Color {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
  uint8_t a = 255;

  // The same colour with alpha `alpha`.
  Color with_alpha(uint8_t alpha) const { return {r, g, b, alpha}; }
  bool operator==(const Color& o) const {
    return r == o.r && g == o.g && b == o.b && a == o.a;
  }
  bool operator!=(const Color& o) const { return !(*this == o); }
};

inline constexpr Color kWhite{255, 255, 255, 255};
inline constexpr Color kBlack{0, 0, 0, 255};

// A point in pixel coordinates.
struct Point {
  double x = 0;
  double y = 0;
};

class Image {
 public:
  // A `width` x `height` canvas filled with `background`; throws
  // std::invalid_argument unless both sizes are positive.
  Image(int width, int height, Color background = kWhite);

  int width() const { return width_; }
  int height() const { return height_; }
  // The pixels, row by row from the top, 4 bytes (R, G, B, A) each.
  const std::vector<uint8_t>& data() const { return data_; }
  // The colour of pixel (x, y), which must lie inside the image.
  Color pixel(int x, int y) const;

  // Restricts all drawing (except fill) to the pixels x0 <= x < x1,
  // y0 <= y < y1, e.g. the data area of a plot.
  void set_clip(int x0, int y0, int x1, int y1);
  // Lets drawing reach the whole image again.
  void reset_clip();

  // Overwrites every pixel with `color`.
  void fill(Color color);
  // Overwrites pixel (x, y) with `color`; outside the clip rectangle it does
  // nothing.
  void set_pixel(int x, int y, Color color);
  // Composites `color` over pixel (x, y) ("source over") with its alpha
  // scaled by `coverage` in [0, 1]; outside the clip rectangle it does
  // nothing.
  void blend_pixel(int x, int y, Color color, double coverage = 1.0);
  // Blends `color` over the pixels x0 <= x < x1, y0 <= y < y1 (clipped).
  void fill_rect(int x0, int y0, int x1, int y1, Color color);

  // Fills the polygon through `points` (even-odd rule, any shape).
  void fill_polygon(const std::vector<Point>& points, Color color);
  // Fills the disc of radius `radius` centred on (cx, cy).
  void fill_circle(double cx, double cy, double radius, Color color);
  // A straight line `width` pixels thick with square ends (each end extends
  // by width / 2), so that a width-1 line from (0, 0) to (9, 0) covers
  // exactly pixels 0..9 of row 0.
  void draw_line(double x0, double y0, double x1, double y1, double width,
                 Color color);
  // Connected line segments through `points` with round joins and ends.
  void draw_polyline(const std::vector<Point>& points, double width,
                     Color color);
  // An arrow from (x0, y0) to its tip at (x1, y1): a shaft `width` thick and
  // a triangular head 3 * width wide and long (shortened to fit short
  // arrows), drawn as one shape.
  void draw_arrow(double x0, double y0, double x1, double y1, double width,
                  Color color);
  // An arrow along the polyline `points` (e.g. a sampled curve) with its tip
  // at the last point: a shaft `width` thick with round joins and a
  // triangular head `head_length` long and `head_width` wide (shortened to the
  // polyline's length), drawn as one shape so that translucent arrows blend
  // once.
  void draw_polyline_arrow(const std::vector<Point>& points, double width,
                           double head_length, double head_width, Color color);

  // Writes the image as an 8-bit RGBA PNG; throws tarmac::InputError naming
  // `path` when the file cannot be created or written.
  void write_png(const std::string& path) const;

 private:
  // Blends `color` with the coverage of the union of `polygons`.
  void fill_shapes(const std::vector<std::vector<Point>>& polygons,
                   Color color);

  // True if (x, y) is inside the image and the clip rectangle.
  bool drawable(int x, int y) const {
    return x >= clip_x0_ && y >= clip_y0_ && x < clip_x1_ && y < clip_y1_;
  }

  int width_;
  int height_;
  std::vector<uint8_t> data_;
  int clip_x0_ = 0, clip_y0_ = 0, clip_x1_, clip_y1_;
};

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_IMAGE_H_
