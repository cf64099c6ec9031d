#include "tarmac/viz/plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tarmac/viz/font.h"
#include "tarmac/viz/ticks.h"

namespace tarmac::viz {
namespace {

constexpr int kTitleScale = 3;
constexpr int kTextScale = 2;
constexpr int kPad = 16;
constexpr int kCapHeight = 7;  // font rows above the baseline
constexpr double kLineWidth = 3;
constexpr double kMarkerRadius = 6;
constexpr uint8_t kBandAlpha = 60;
constexpr Color kTextColor{30, 30, 30, 255};
constexpr Color kNoteColor{90, 90, 90, 255};
constexpr Color kGridColor{228, 228, 228, 255};
constexpr Color kFrameColor{110, 110, 110, 255};

// One axis in transformed coordinates (log2 of x on a log2 axis).
struct Axis {
  double lo = 0;
  double hi = 1;
  std::vector<double> ticks;
  std::vector<std::string> labels;
};

// Keeps the ticks (and labels) inside [lo, hi].
void drop_outside_ticks(Axis* axis) {
  const double eps = 1e-9 * std::max(1.0, std::abs(axis->hi - axis->lo));
  Axis kept = *axis;
  kept.ticks.clear();
  kept.labels.clear();
  for (size_t i = 0; i < axis->ticks.size(); ++i) {
    if (axis->ticks[i] >= axis->lo - eps && axis->ticks[i] <= axis->hi + eps) {
      kept.ticks.push_back(axis->ticks[i]);
      kept.labels.push_back(axis->labels[i]);
    }
  }
  *axis = kept;
}

// An axis with nice ticks whose range is widened to the outer ticks.
Axis nice_axis(double lo, double hi) {
  const Ticks ticks = nice_ticks(lo, hi);
  Axis axis;
  axis.ticks = ticks.values;
  axis.labels = format_ticks(ticks.values, ticks.step);
  axis.lo = ticks.values.front();
  axis.hi = ticks.values.back();
  return axis;
}

// Widens the axis by `fraction` of its span on both sides (markers at the
// ends of the data would otherwise be cut in half by the frame).
void pad_axis(Axis* axis, double fraction) {
  const double span = axis->hi - axis->lo;
  const double pad = span > 0 ? span * fraction : 0.5;
  axis->lo -= pad;
  axis->hi += pad;
}

bool finite(double v) { return std::isfinite(v); }

// Splits the finite points of a line into runs without gaps.
std::vector<std::vector<Point>> split_at_gaps(const std::vector<Point>& pts) {
  std::vector<std::vector<Point>> runs(1);
  for (const Point& p : pts) {
    if (finite(p.x) && finite(p.y)) {
      runs.back().push_back(p);
    } else if (!runs.back().empty()) {
      runs.emplace_back();
    }
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

// How many points sampled along the polylines fall in [x0, x1) x [y0, y1).
int points_inside(const std::vector<std::vector<Point>>& lines, int x0, int y0,
                  int x1, int y1) {
  auto inside = [&](double x, double y) {
    return x >= x0 && x < x1 && y >= y0 && y < y1;
  };
  int count = 0;
  for (const auto& line : lines) {
    if (line.size() == 1) count += inside(line[0].x, line[0].y);
    for (size_t i = 0; i + 1 < line.size(); ++i) {
      for (int k = 0; k <= 10; ++k) {
        const double t = k / 10.0;
        count += inside(line[i].x + t * (line[i + 1].x - line[i].x),
                        line[i].y + t * (line[i + 1].y - line[i].y));
      }
    }
  }
  return count;
}

// Draws `text` horizontally centred on `cx` with its top at `y`.
void draw_centered(Image& image, int cx, int y, const std::string& text,
                   Color color, int scale) {
  draw_text(image, cx - text_width(text, scale) / 2, y, text, color, scale);
}

// A rectangle outline `thickness` pixels wide inside [x0, x1) x [y0, y1).
void draw_frame(Image& image, int x0, int y0, int x1, int y1, int thickness,
                Color color) {
  image.fill_rect(x0, y0, x1, y0 + thickness, color);
  image.fill_rect(x0, y1 - thickness, x1, y1, color);
  image.fill_rect(x0, y0 + thickness, x0 + thickness, y1 - thickness, color);
  image.fill_rect(x1 - thickness, y0 + thickness, x1, y1 - thickness, color);
}

// The data area of a plot and the mapping of data values to pixels.
struct Frame {
  int left, top, right, bottom;
  Axis x_axis, y_axis;
  bool log2;

  double tx(double x) const { return log2 ? std::log2(x) : x; }
  // Pixel column of a transformed x value.
  double column(double t) const {
    return left + (t - x_axis.lo) / (x_axis.hi - x_axis.lo) * (right - left);
  }
  double px(double x) const { return column(tx(x)); }
  double py(double y) const {
    return bottom - (y - y_axis.lo) / (y_axis.hi - y_axis.lo) * (bottom - top);
  }
};

// Fills the band between the low and high edges, one polygon per run of
// points where both edges are finite.
void draw_band(Image& image, const std::vector<Point>& low,
               const std::vector<Point>& high, Color color) {
  std::vector<Point> upper, lower;
  for (size_t i = 0; i <= low.size(); ++i) {
    if (i < low.size() && finite(low[i].y) && finite(high[i].y)) {
      upper.push_back(high[i]);
      lower.push_back(low[i]);
      continue;
    }
    if (upper.size() >= 2) {
      upper.insert(upper.end(), lower.rbegin(), lower.rend());
      image.fill_polygon(upper, color);
    }
    upper.clear();
    lower.clear();
  }
}

// Vertical error bars with caps.
void draw_error_bars(Image& image, const std::vector<Point>& low,
                     const std::vector<Point>& high, Color color) {
  for (size_t i = 0; i < low.size(); ++i) {
    if (!finite(low[i].y) || !finite(high[i].y)) continue;
    const double x = low[i].x;
    image.draw_line(x, low[i].y, x, high[i].y, 2, color);
    image.draw_line(x - 7, low[i].y, x + 7, low[i].y, 2, color);
    image.draw_line(x - 7, high[i].y, x + 7, high[i].y, 2, color);
  }
}

// A fixed range [lo, hi] with the nice ticks inside it.
Axis fixed_axis(double lo, double hi) {
  const Ticks ticks = nice_ticks(lo, hi);
  Axis axis;
  axis.ticks = ticks.values;
  axis.labels = format_ticks(ticks.values, ticks.step);
  axis.lo = lo;
  axis.hi = hi;
  drop_outside_ticks(&axis);
  return axis;
}

// The x axis over the transformed data range [lo, hi]: explicit ticks when
// given, powers of two on a log2 axis, nice ticks otherwise (starting at a
// tick, ending with the data); padded when markers sit at the ends.
Axis x_axis_for(double lo, double hi, const std::vector<double>& positions,
                const std::vector<std::string>& labels, bool log2,
                bool markers) {
  Axis axis;
  if (!positions.empty()) {
    axis.ticks = positions;
    axis.labels = labels;
    axis.lo =
        std::min(lo, *std::min_element(positions.begin(), positions.end()));
    axis.hi =
        std::max(hi, *std::max_element(positions.begin(), positions.end()));
    pad_axis(&axis, 0.06);
  } else if (log2) {
    axis.lo = std::floor(lo);
    axis.hi = std::max(std::ceil(hi), axis.lo + 1);
    const int stride = axis.hi - axis.lo > 12 ? 2 : 1;
    for (double k = axis.lo; k <= axis.hi; k += stride) {
      axis.ticks.push_back(k);
      axis.labels.push_back(format_si(std::exp2(k)));
    }
    if (markers) pad_axis(&axis, 0.04);
  } else {
    axis = nice_axis(lo, hi);
    if (markers) {
      pad_axis(&axis, 0.04);
    } else if (hi > axis.lo) {
      axis.hi = hi;  // lines end at the frame; the start stays on a tick
    }
  }
  drop_outside_ticks(&axis);
  return axis;
}

// Grid lines and tick labels of both axes; x labels that would overlap their
// left neighbour are skipped.
void draw_axes(Image& image, const Frame& f) {
  int last_label_end = std::numeric_limits<int>::min() / 2;
  for (size_t i = 0; i < f.x_axis.ticks.size(); ++i) {
    const int x = static_cast<int>(std::lround(f.column(f.x_axis.ticks[i])));
    image.fill_rect(x, f.top, x + 1, f.bottom, kGridColor);
    const int w = text_width(f.x_axis.labels[i], kTextScale);
    if (x - w / 2 < last_label_end + 10) continue;
    draw_text(image, x - w / 2, f.bottom + 10, f.x_axis.labels[i], kTextColor,
              kTextScale);
    last_label_end = x - w / 2 + w;
  }
  for (size_t i = 0; i < f.y_axis.ticks.size(); ++i) {
    const int y = static_cast<int>(std::lround(f.py(f.y_axis.ticks[i])));
    image.fill_rect(f.left, y, f.right, y + 1, kGridColor);
    draw_text(image, f.left - 10 - text_width(f.y_axis.labels[i], kTextScale),
              y - kCapHeight * kTextScale / 2, f.y_axis.labels[i], kTextColor,
              kTextScale);
  }
}

// The legend, in the corner of the frame that hides the least of `drawn`.
void draw_legend(Image& image, const Frame& f,
                 const std::vector<Series>& series, bool markers,
                 const std::vector<std::vector<Point>>& drawn) {
  std::vector<const Series*> named;
  int name_width = 0;
  for (const Series& s : series) {
    if (s.name.empty()) continue;
    named.push_back(&s);
    name_width = std::max(name_width, text_width(s.name, kTextScale));
  }
  if (named.empty()) return;
  const int row_h = text_height(kTextScale) + 8;
  const int box_w = 12 + 36 + 10 + name_width + 12;
  const int box_h = 10 + static_cast<int>(named.size()) * row_h;
  const int inset = 12;
  // Preference order on ties: top right, top left, bottom right, bottom left.
  const int corners[4][2] = {
      {f.right - inset - box_w, f.top + inset},
      {f.left + inset, f.top + inset},
      {f.right - inset - box_w, f.bottom - inset - box_h},
      {f.left + inset, f.bottom - inset - box_h}};
  int best = 0, best_count = std::numeric_limits<int>::max();
  for (int c = 0; c < 4; ++c) {
    const int count =
        points_inside(drawn, corners[c][0], corners[c][1],
                      corners[c][0] + box_w, corners[c][1] + box_h);
    if (count < best_count) best = c, best_count = count;
  }
  const int bx = corners[best][0], by = corners[best][1];
  image.fill_rect(bx, by, bx + box_w, by + box_h, kWhite.with_alpha(230));
  draw_frame(image, bx, by, bx + box_w, by + box_h, 1, kFrameColor);
  for (size_t i = 0; i < named.size(); ++i) {
    const int cy = by + 6 + static_cast<int>(i) * row_h + row_h / 2;
    image.draw_line(bx + 12, cy, bx + 48, cy, kLineWidth, named[i]->color);
    if (markers) {
      image.fill_circle(bx + 30, cy, kMarkerRadius, named[i]->color);
    }
    draw_text(image, bx + 58, cy - kCapHeight * kTextScale / 2, named[i]->name,
              kTextColor, kTextScale);
  }
}

}  // namespace

LinePlot::LinePlot(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)),
      x_label_(std::move(x_label)),
      y_label_(std::move(y_label)) {}

void LinePlot::add_series(Series series) {
  const size_t n = series.x.size();
  const bool has_range = !series.y_low.empty() || !series.y_high.empty();
  if (series.y.size() != n ||
      (has_range && (series.y_low.size() != n || series.y_high.size() != n))) {
    throw std::invalid_argument("series '" + series.name +
                                "': x, y and range lengths differ");
  }
  series_.push_back(std::move(series));
}

void LinePlot::set_y_range(double lo, double hi) { y_range_ = {lo, hi}; }

void LinePlot::set_x_scale(AxisScale scale) { x_scale_ = scale; }

void LinePlot::set_x_ticks(std::vector<double> positions,
                           std::vector<std::string> labels) {
  if (positions.size() != labels.size()) {
    throw std::invalid_argument("x tick positions and labels differ in length");
  }
  x_tick_positions_ = std::move(positions);
  x_tick_labels_ = std::move(labels);
}

Image LinePlot::render(int width, int height) const {
  if (width < 320 || height < 240) {
    throw std::invalid_argument("plot size must be at least 320 x 240");
  }
  Frame f;
  f.log2 = x_scale_ == AxisScale::kLog2;

  // Data ranges, x in transformed coordinates.
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  for (const Series& s : series_) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (f.log2 && !(s.x[i] > 0)) {
        throw std::invalid_argument("log2 x axis needs positive x values");
      }
      if (!finite(s.x[i])) continue;
      x_min = std::min(x_min, f.tx(s.x[i]));
      x_max = std::max(x_max, f.tx(s.x[i]));
      for (double v : {s.y[i], s.y_low.empty() ? s.y[i] : s.y_low[i],
                       s.y_high.empty() ? s.y[i] : s.y_high[i]}) {
        if (!finite(v)) continue;
        y_min = std::min(y_min, v);
        y_max = std::max(y_max, v);
      }
    }
  }
  if (!(x_min <= x_max)) x_min = 0, x_max = 1;
  if (!(y_min <= y_max)) y_min = 0, y_max = 1;

  std::vector<double> tick_positions;
  for (double x : x_tick_positions_) tick_positions.push_back(f.tx(x));
  f.x_axis = x_axis_for(x_min, x_max, tick_positions, x_tick_labels_, f.log2,
                        markers_);
  if (y_range_) {
    f.y_axis = fixed_axis(y_range_->first, y_range_->second);
  } else {
    f.y_axis = nice_axis(y_min, y_max);
    if (markers_) pad_axis(&f.y_axis, 0.04);
  }

  // Margins sized from the text they hold.
  const int text_h = text_height(kTextScale);
  int y_tick_width = 0;
  for (const auto& label : f.y_axis.labels) {
    y_tick_width = std::max(y_tick_width, text_width(label, kTextScale));
  }
  f.top = kPad + text_height(kTitleScale) + 14;
  if (!note_.empty()) f.top += text_h + 6;
  f.left = kPad + text_h + 14 + y_tick_width + 10;
  f.right = width - 32;
  f.bottom = height - (kPad + 2 * text_h + 26);

  Image image(width, height);
  const int mid_x = (f.left + f.right) / 2;
  draw_centered(image, mid_x, kPad, title_, kTextColor, kTitleScale);
  if (!note_.empty()) {
    draw_centered(image, mid_x, kPad + text_height(kTitleScale) + 8, note_,
                  kNoteColor, kTextScale);
  }
  draw_axes(image, f);
  draw_centered(image, mid_x, f.bottom + 10 + text_h + 14, x_label_, kTextColor,
                kTextScale);
  draw_text_up(image, kPad,
               (f.top + f.bottom) / 2 - text_width(y_label_, kTextScale) / 2,
               y_label_, kTextColor, kTextScale);

  // Data, clipped to the frame; the drawn lines are kept to place the legend.
  image.set_clip(f.left, f.top, f.right, f.bottom);
  std::vector<std::vector<Point>> drawn;
  for (const Series& s : series_) {
    const size_t n = s.x.size();
    std::vector<Point> line(n), low, high;
    for (size_t i = 0; i < n; ++i) {
      line[i] = {f.px(s.x[i]), f.py(s.y[i])};
      if (s.y_low.empty()) continue;
      low.push_back({line[i].x, f.py(s.y_low[i])});
      high.push_back({line[i].x, f.py(s.y_high[i])});
    }
    if (!low.empty() && range_style_ == RangeStyle::kBand) {
      draw_band(image, low, high, s.color.with_alpha(kBandAlpha));
      for (const auto* edge : {&low, &high}) {
        for (auto& run : split_at_gaps(*edge)) drawn.push_back(std::move(run));
      }
    } else if (!low.empty()) {
      draw_error_bars(image, low, high, s.color);
      for (size_t i = 0; i < n; ++i) drawn.push_back({low[i], high[i]});
    }
    for (auto& run : split_at_gaps(line)) {
      image.draw_polyline(run, kLineWidth, s.color);
      if (markers_) {
        for (const Point& p : run) {
          image.fill_circle(p.x, p.y, kMarkerRadius, s.color);
        }
      }
      drawn.push_back(std::move(run));
    }
  }
  image.reset_clip();
  draw_frame(image, f.left - 1, f.top - 1, f.right + 1, f.bottom + 1, 2,
             kFrameColor);
  draw_legend(image, f, series_, markers_, drawn);
  return image;
}

}  // namespace tarmac::viz
