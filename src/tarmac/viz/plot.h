// Line plots rendered to an Image: a title, axis labels, nice ticks with grid
// lines, one line per series with an optional low/high range drawn as a
// translucent band or as error bars, optional point markers, and a legend.
// The x axis is linear, log2 (e.g. message sizes 1, 4, 16, 64) or
// categorical (explicit tick positions with labels).
#ifndef TARMAC_VIZ_PLOT_H_
#define TARMAC_VIZ_PLOT_H_

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tarmac/viz/image.h"

namespace tarmac::viz {

// One line of a plot.
struct Series {
  std::string name;  // legend entry
  Color color;
  std::vector<double> x;
  std::vector<double> y;
  // Optional range around y (both empty or both as long as y), e.g. mean +-
  // standard error.
  std::vector<double> y_low;
  std::vector<double> y_high;
};

// How a series' y_low..y_high range is drawn.
enum class RangeStyle { kBand, kErrorBars };

// Mapping of data x values to the horizontal axis.
enum class AxisScale { kLinear, kLog2 };

class LinePlot {
 public:
  LinePlot(std::string title, std::string x_label, std::string y_label);

  // Adds a series; throws std::invalid_argument if x and y (or the range)
  // have different lengths.
  void add_series(Series series);
  // Fixes the y axis to [lo, hi] instead of fitting the data; data outside is
  // clipped.
  void set_y_range(double lo, double hi);
  // Maps x linearly (default) or by log2; log2 needs every x to be positive.
  void set_x_scale(AxisScale scale);
  // Puts x ticks at `positions` with `labels` instead of automatic ones (for
  // categories at 0, 1, ... or the data's own values); throws
  // std::invalid_argument if the lengths differ.
  void set_x_ticks(std::vector<double> positions,
                   std::vector<std::string> labels);
  // Draws each point as a marker (lines still join them).
  void set_markers(bool markers) { markers_ = markers; }
  // Chooses band (default) or error-bar rendering of the series ranges.
  void set_range_style(RangeStyle style) { range_style_ = style; }
  // A line of smaller text under the title, e.g. what the bands mean.
  void set_note(std::string note) { note_ = std::move(note); }

  // Draws the plot on a white `width` x `height` image: title at text scale
  // 3, labels, ticks and legend at scale 2. Throws std::invalid_argument for
  // sizes below 320 x 240 or a log2 axis with non-positive x.
  Image render(int width = 1200, int height = 800) const;

 private:
  std::string title_, x_label_, y_label_, note_;
  std::vector<Series> series_;
  std::optional<std::pair<double, double>> y_range_;
  AxisScale x_scale_ = AxisScale::kLinear;
  std::vector<double> x_tick_positions_;
  std::vector<std::string> x_tick_labels_;
  bool markers_ = false;
  RangeStyle range_style_ = RangeStyle::kBand;
};

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_PLOT_H_
