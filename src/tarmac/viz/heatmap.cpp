#include "tarmac/viz/heatmap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "tarmac/viz/colormap.h"
#include "tarmac/viz/font.h"
#include "tarmac/viz/ticks.h"

namespace tarmac::viz {
namespace {

constexpr int kPad = 24;
constexpr int kTitleScale = 3;
constexpr int kTextScale = 2;
constexpr int kBarGap = 28;
constexpr int kBarWidth = 24;
constexpr int kTickLength = 6;
constexpr Color kText{30, 30, 30, 255};
constexpr Color kNote{90, 90, 90, 255};
constexpr Color kFrame{110, 110, 110, 255};

std::string two_decimals(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  // "0.42" reads better as ".42" in narrow cells.
  std::string s = buf;
  if (s.rfind("0.", 0) == 0) s.erase(0, 1);
  return s;
}

// Light text on the dark end of viridis, dark text on the light end.
Color label_color(double t) {
  return t < 0.55 ? kWhite : Color{20, 20, 20, 255};
}

}  // namespace

Image render_heatmap(const HeatmapSpec& spec, const SceneDrawer& scene,
                     int cell, GridFrame* grid_out) {
  if (spec.values.size() != static_cast<size_t>(spec.rows) * spec.cols) {
    throw std::invalid_argument("heatmap needs rows x cols values");
  }
  if (cell <= 0) cell = default_cell_size(spec.rows, spec.cols);
  double max_value = 0;
  for (double v : spec.values) {
    if (std::isfinite(v)) max_value = std::max(max_value, v);
  }
  const Ticks ticks = nice_ticks(0, max_value > 0 ? max_value : 1, 5);
  const double hi = ticks.values.back();
  const std::vector<std::string> tick_labels =
      format_ticks(ticks.values, ticks.step);

  int label_w = 0;
  for (const auto& l : tick_labels) {
    label_w = std::max(label_w, text_width(l, kTextScale));
  }
  const int map_w = spec.cols * cell;
  const int bar_x = kPad + map_w + kBarGap;
  const int label_x = bar_x + kBarWidth + kTickLength + 6;
  const int axis_label_x = label_x + label_w + 12;
  const int width = std::max(axis_label_x + text_height(kTextScale) + kPad,
                             kPad + text_width(spec.title, kTitleScale) + kPad);
  // The note wraps to the figure's width rather than widening it.
  const std::vector<std::string> note =
      wrap_text(spec.note, width - 2 * kPad, kTextScale);
  const int title_h = text_height(kTitleScale);
  const int note_line = text_height(kTextScale) + 6;
  const int note_h = static_cast<int>(note.size()) * note_line;
  const GridFrame grid{kPad, kPad + title_h + 12 + note_h, cell, spec.rows,
                       spec.cols};
  const int height = grid.y0 + grid.height() + kPad;
  Image image(width, height, kWhite);
  if (grid_out) *grid_out = grid;

  draw_text(image, kPad, kPad, spec.title, kText, kTitleScale);
  for (size_t i = 0; i < note.size(); ++i) {
    draw_text(image, kPad, kPad + title_h + 8 + static_cast<int>(i) * note_line,
              note[i], kNote, kTextScale);
  }
  scene.draw_map(image, grid);
  const int value_scale = cell >= 56 ? 2 : 1;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const double v = spec.values[static_cast<size_t>(r) * spec.cols + c];
      if (!std::isfinite(v)) continue;
      const double t = v / hi;
      const int x = grid.x0 + c * cell, y = grid.y0 + r * cell;
      image.fill_rect(x, y, x + cell, y + cell, viridis(t));
      const std::string label = two_decimals(v);
      draw_text(image, x + (cell - text_width(label, value_scale)) / 2,
                y + (cell - 7 * value_scale) / 2, label, label_color(t),
                value_scale);
    }
  }
  scene.draw_outlines(image, grid);

  // Colour bar: 0 at the bottom, hi at the top.
  const int bar_top = grid.y0, bar_bottom = grid.y0 + grid.height() - 1;
  for (int y = bar_top; y <= bar_bottom; ++y) {
    const double t =
        static_cast<double>(bar_bottom - y) / (bar_bottom - bar_top);
    image.fill_rect(bar_x, y, bar_x + kBarWidth, y + 1, viridis(t));
  }
  image.draw_polyline({{bar_x - 0.5, bar_top - 0.5},
                       {bar_x + kBarWidth - 0.5, bar_top - 0.5},
                       {bar_x + kBarWidth - 0.5, bar_bottom + 0.5},
                       {bar_x - 0.5, bar_bottom + 0.5},
                       {bar_x - 0.5, bar_top - 0.5}},
                      1, kFrame);
  for (size_t k = 0; k < ticks.values.size(); ++k) {
    const double y = bar_bottom - ticks.values[k] / hi * (bar_bottom - bar_top);
    image.draw_line(bar_x + kBarWidth, y, bar_x + kBarWidth + kTickLength - 1,
                    y, 1, kFrame);
    draw_text(image, label_x, static_cast<int>(std::lround(y)) - 7,
              tick_labels[k], kText, kTextScale);
  }
  const int label_len = text_width(spec.value_label, kTextScale);
  draw_text_up(image, axis_label_x,
               bar_top + std::max(0, (grid.height() - label_len) / 2),
               spec.value_label, kText, kTextScale);
  return image;
}

}  // namespace tarmac::viz
