#include "tarmac/viz/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "tarmac/util/params.h"

namespace tarmac::viz {
namespace {

// Samples per pixel along each axis. Sample m of pixel i sits at
// i - 0.5 + (m + 0.5) / kSub, so it never falls on a pixel boundary and shapes
// aligned to pixel edges get exactly full or zero coverage.
constexpr int kSub = 4;

// The union (per-pixel maximum) of the coverage of several polygons, over the
// pixels [x0, x1) x [y0, y1).
class CoverageMask {
 public:
  CoverageMask(int x0, int y0, int x1, int y1)
      : x0_(x0),
        y0_(y0),
        w_(std::max(0, x1 - x0)),
        h_(std::max(0, y1 - y0)),
        coverage_(static_cast<size_t>(w_) * h_, 0.0f),
        row_counts_(w_, 0) {}

  // Adds the even-odd interior of `points`.
  void add_polygon(const std::vector<Point>& points) {
    if (points.size() < 3 || w_ == 0 || h_ == 0) return;
    double min_y = points[0].y, max_y = points[0].y;
    for (const Point& p : points) {
      min_y = std::min(min_y, p.y);
      max_y = std::max(max_y, p.y);
    }
    const int row_lo = std::max(y0_, static_cast<int>(std::floor(min_y)));
    const int row_hi =
        std::min(y0_ + h_ - 1, static_cast<int>(std::ceil(max_y)));
    std::vector<double> crossings;
    for (int row = row_lo; row <= row_hi; ++row) {
      std::fill(row_counts_.begin(), row_counts_.end(), 0);
      bool any = false;
      for (int k = 0; k < kSub; ++k) {
        const double sy = row - 0.5 + (k + 0.5) / kSub;
        crossings.clear();
        for (size_t i = 0; i < points.size(); ++i) {
          const Point& a = points[i];
          const Point& b = points[(i + 1) % points.size()];
          if ((a.y <= sy && sy < b.y) || (b.y <= sy && sy < a.y)) {
            crossings.push_back(a.x + (sy - a.y) * (b.x - a.x) / (b.y - a.y));
          }
        }
        std::sort(crossings.begin(), crossings.end());
        for (size_t i = 0; i + 1 < crossings.size(); i += 2) {
          any |= add_span(crossings[i], crossings[i + 1]);
        }
      }
      if (!any) continue;
      float* out = &coverage_[static_cast<size_t>(row - y0_) * w_];
      for (int i = 0; i < w_; ++i) {
        out[i] = std::max(out[i], row_counts_[i] / float(kSub * kSub));
      }
    }
  }

  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int width() const { return w_; }
  int height() const { return h_; }
  float at(int i, int j) const {
    return coverage_[static_cast<size_t>(j) * w_ + i];
  }

 private:
  // Counts the samples of the current sub-row with xa <= x < xb; true if any.
  bool add_span(double xa, double xb) {
    const long lo_limit = static_cast<long>(x0_) * kSub;
    const long hi_limit = static_cast<long>(x0_ + w_) * kSub;
    const long s0 = std::max(
        lo_limit, static_cast<long>(std::ceil(kSub * (xa + 0.5) - 0.5)));
    const long s1 = std::min(
        hi_limit, static_cast<long>(std::ceil(kSub * (xb + 0.5) - 0.5)));
    for (long s = s0; s < s1; ++s) ++row_counts_[s / kSub - x0_];
    return s0 < s1;
  }

  int x0_, y0_, w_, h_;
  std::vector<float> coverage_;
  std::vector<int> row_counts_;
};

// The quadrilateral of a segment `width` thick, extended by `extend` at both
// ends; empty for a zero-length segment.
std::vector<Point> segment_quad(Point a, Point b, double width, double extend) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  if (len == 0) return {};
  const double ux = dx / len, uy = dy / len;
  const double nx = -uy * width / 2, ny = ux * width / 2;
  const Point s{a.x - ux * extend, a.y - uy * extend};
  const Point e{b.x + ux * extend, b.y + uy * extend};
  return {{s.x + nx, s.y + ny},
          {e.x + nx, e.y + ny},
          {e.x - nx, e.y - ny},
          {s.x - nx, s.y - ny}};
}

// A regular polygon approximating a circle, with edges about a pixel long.
std::vector<Point> circle_polygon(double cx, double cy, double radius) {
  const int n =
      std::clamp(static_cast<int>(std::ceil(2 * M_PI * radius)), 12, 512);
  std::vector<Point> points(n);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    points[i] = {cx + radius * std::cos(t), cy + radius * std::sin(t)};
  }
  return points;
}

// Writes `rows` as an RGBA PNG to the open `file`; returns false on a libpng
// error. Kept free of objects with destructors because libpng reports errors
// with longjmp.
bool write_png_rows(FILE* file, int width, int height, png_bytep* rows) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Image::Image(int width, int height, Color background)
    : width_(width), height_(height), clip_x1_(width), clip_y1_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("image size must be positive");
  }
  data_.resize(static_cast<size_t>(width) * height * 4);
  fill(background);
}

void Image::set_clip(int x0, int y0, int x1, int y1) {
  clip_x0_ = std::clamp(x0, 0, width_);
  clip_y0_ = std::clamp(y0, 0, height_);
  clip_x1_ = std::clamp(x1, clip_x0_, width_);
  clip_y1_ = std::clamp(y1, clip_y0_, height_);
}

void Image::reset_clip() { set_clip(0, 0, width_, height_); }

Color Image::pixel(int x, int y) const {
  const uint8_t* p = &data_[(static_cast<size_t>(y) * width_ + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

void Image::fill(Color color) {
  for (size_t i = 0; i < data_.size(); i += 4) {
    data_[i] = color.r;
    data_[i + 1] = color.g;
    data_[i + 2] = color.b;
    data_[i + 3] = color.a;
  }
}

void Image::set_pixel(int x, int y, Color color) {
  if (!drawable(x, y)) return;
  uint8_t* p = &data_[(static_cast<size_t>(y) * width_ + x) * 4];
  p[0] = color.r;
  p[1] = color.g;
  p[2] = color.b;
  p[3] = color.a;
}

void Image::blend_pixel(int x, int y, Color color, double coverage) {
  if (!drawable(x, y)) return;
  const double sa = color.a / 255.0 * std::clamp(coverage, 0.0, 1.0);
  if (sa <= 0) return;
  uint8_t* p = &data_[(static_cast<size_t>(y) * width_ + x) * 4];
  const double da = p[3] / 255.0;
  const double oa = sa + da * (1 - sa);
  const uint8_t src[3] = {color.r, color.g, color.b};
  for (int c = 0; c < 3; ++c) {
    const double v = (src[c] * sa + p[c] * da * (1 - sa)) / oa;
    p[c] = static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
  }
  p[3] = static_cast<uint8_t>(std::lround(oa * 255));
}

void Image::fill_rect(int x0, int y0, int x1, int y1, Color color) {
  for (int y = std::max(clip_y0_, y0); y < std::min(clip_y1_, y1); ++y) {
    for (int x = std::max(clip_x0_, x0); x < std::min(clip_x1_, x1); ++x) {
      blend_pixel(x, y, color);
    }
  }
}

void Image::fill_shapes(const std::vector<std::vector<Point>>& polygons,
                        Color color) {
  double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
  for (const auto& polygon : polygons) {
    for (const Point& p : polygon) {
      min_x = std::min(min_x, p.x);
      min_y = std::min(min_y, p.y);
      max_x = std::max(max_x, p.x);
      max_y = std::max(max_y, p.y);
    }
  }
  if (min_x > max_x) return;
  // Clamp before converting so that far-off shapes cannot overflow an int.
  auto clamp_x = [&](double v) { return std::clamp(v, -1.0, width_ + 1.0); };
  auto clamp_y = [&](double v) { return std::clamp(v, -1.0, height_ + 1.0); };
  const int x0 =
      std::max(clip_x0_, static_cast<int>(std::floor(clamp_x(min_x))));
  const int y0 =
      std::max(clip_y0_, static_cast<int>(std::floor(clamp_y(min_y))));
  const int x1 =
      std::min(clip_x1_, static_cast<int>(std::ceil(clamp_x(max_x))) + 1);
  const int y1 =
      std::min(clip_y1_, static_cast<int>(std::ceil(clamp_y(max_y))) + 1);
  CoverageMask mask(x0, y0, x1, y1);
  for (const auto& polygon : polygons) mask.add_polygon(polygon);
  for (int j = 0; j < mask.height(); ++j) {
    for (int i = 0; i < mask.width(); ++i) {
      const float c = mask.at(i, j);
      if (c > 0) blend_pixel(mask.x0() + i, mask.y0() + j, color, c);
    }
  }
}

void Image::fill_polygon(const std::vector<Point>& points, Color color) {
  fill_shapes({points}, color);
}

void Image::fill_circle(double cx, double cy, double radius, Color color) {
  if (radius <= 0) return;
  fill_shapes({circle_polygon(cx, cy, radius)}, color);
}

void Image::draw_line(double x0, double y0, double x1, double y1, double width,
                      Color color) {
  fill_shapes({segment_quad({x0, y0}, {x1, y1}, width, width / 2)}, color);
}

void Image::draw_polyline(const std::vector<Point>& points, double width,
                          Color color) {
  std::vector<std::vector<Point>> shapes;
  for (size_t i = 0; i < points.size(); ++i) {
    shapes.push_back(circle_polygon(points[i].x, points[i].y, width / 2));
    if (i + 1 < points.size()) {
      shapes.push_back(segment_quad(points[i], points[i + 1], width, 0));
    }
  }
  fill_shapes(shapes, color);
}

void Image::draw_arrow(double x0, double y0, double x1, double y1, double width,
                       Color color) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double len = std::hypot(dx, dy);
  if (len == 0) return;
  const double ux = dx / len, uy = dy / len;
  const double nx = -uy, ny = ux;
  const double head_len = std::min(3 * width, len);
  const double head_half = 1.5 * width, shaft_half = width / 2;
  const double bx = x1 - ux * head_len, by = y1 - uy * head_len;
  fill_polygon({{x0 + nx * shaft_half, y0 + ny * shaft_half},
                {bx + nx * shaft_half, by + ny * shaft_half},
                {bx + nx * head_half, by + ny * head_half},
                {x1, y1},
                {bx - nx * head_half, by - ny * head_half},
                {bx - nx * shaft_half, by - ny * shaft_half},
                {x0 - nx * shaft_half, y0 - ny * shaft_half}},
               color);
}

void Image::draw_polyline_arrow(const std::vector<Point>& points, double width,
                                double head_length, double head_width,
                                Color color) {
  if (points.size() < 2) return;
  double total = 0;
  for (size_t i = 1; i < points.size(); ++i) {
    total += std::hypot(points[i].x - points[i - 1].x,
                        points[i].y - points[i - 1].y);
  }
  if (total == 0) return;
  head_length = std::min(head_length, total);
  // Walk back from the tip to the head's base; the shaft stops there so that
  // its round end does not poke out of the head's sides.
  std::vector<Point> shaft(points.begin(), points.end());
  double left = head_length;
  Point base = shaft.back();
  while (shaft.size() >= 2) {
    const Point b = shaft.back(), a = shaft[shaft.size() - 2];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len >= left) {
      const double f = len > 0 ? left / len : 0;
      base = {b.x + (a.x - b.x) * f, b.y + (a.y - b.y) * f};
      shaft.back() = base;
      break;
    }
    left -= len;
    shaft.pop_back();
    base = shaft.back();
  }
  const Point tip = points.back();
  const double dx = tip.x - base.x, dy = tip.y - base.y;
  const double len = std::hypot(dx, dy);
  std::vector<std::vector<Point>> shapes;
  if (len > 0) {
    const double nx = -dy / len * head_width / 2,
                 ny = dx / len * head_width / 2;
    shapes.push_back(
        {{base.x + nx, base.y + ny}, tip, {base.x - nx, base.y - ny}});
  }
  for (size_t i = 0; i + 1 < shaft.size(); ++i) {
    shapes.push_back(circle_polygon(shaft[i].x, shaft[i].y, width / 2));
    shapes.push_back(segment_quad(shaft[i], shaft[i + 1], width, 0));
  }
  fill_shapes(shapes, color);
}

void Image::write_png(const std::string& path) const {
  FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw InputError("cannot create PNG file '" + path + "'");
  }
  std::vector<png_bytep> rows(height_);
  for (int y = 0; y < height_; ++y) {
    rows[y] =
        const_cast<png_bytep>(&data_[static_cast<size_t>(y) * width_ * 4]);
  }
  const bool ok = write_png_rows(file, width_, height_, rows.data());
  const bool closed = std::fclose(file) == 0;
  if (!ok || !closed) throw InputError("cannot write PNG file '" + path + "'");
}

}  // namespace tarmac::viz
