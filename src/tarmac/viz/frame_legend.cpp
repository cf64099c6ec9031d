#include "tarmac/viz/frame_legend.h"

#include <algorithm>
#include <cstdio>

#include "tarmac/viz/agent_glyphs.h"
#include "tarmac/viz/font.h"

namespace tarmac::viz {
namespace {

constexpr int kScale = 2;
constexpr int kLine = 24;         // text line pitch
constexpr int kEntryGap = 8;      // extra space after an entry
constexpr int kGlyphColumn = 40;  // glyph area left of the labels
constexpr double kDiscRadius = 13;
constexpr int kTableLine = kLine - 2;
constexpr int kOneColumnAgents = 10;
constexpr Color kText{30, 30, 30, 255};
constexpr Color kNote{95, 95, 95, 255};
constexpr Color kCollision{225, 25, 25, 255};
constexpr Color kSwatchBorder{120, 120, 120, 255};

// Lays out legend entries top-down; with a null image it only measures.
class Column {
 public:
  Column(Image* image, int x, int y, int width)
      : image_(image), x_(x), y_(y), top_(y), width_(width) {}

  // Wrapped text in the label column (or over the full width if `indent` is
  // false); returns the top of its first line.
  int text(const std::string& s, Color color, bool indent = true) {
    const int x = indent ? x_ + kGlyphColumn : x_;
    const int first = y_;
    for (const std::string& line : wrap_text(s, x_ + width_ - x, kScale)) {
      if (image_) draw_text(*image_, x, y_, line, color, kScale);
      y_ += kLine;
    }
    return first;
  }
  // A labelled entry; `glyph` draws into the glyph area centred at (cx, cy).
  template <typename Glyph>
  void entry(const std::string& label, Glyph glyph) {
    const int top = text(label, kText);
    if (image_) glyph(*image_, Point{x_ + kGlyphColumn / 2.0 - 4, top + 6.5});
    y_ += kEntryGap;
  }
  void gap(int pixels) { y_ += pixels; }
  int x() const { return x_; }
  int y() const { return y_; }
  int height() const { return y_ - top_; }
  Image* image() const { return image_; }

 private:
  Image* image_;
  int x_, y_, top_, width_;
};

std::string fixed(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

void draw_weight_scale(Column& col) {
  const double weights[3] = {0.25, 0.5, 1.0};
  const char* labels[3] = {"0.25", "0.5", "1"};
  const int top = col.y();
  for (int k = 0; k < 3; ++k) {
    const double x0 = col.x() + kGlyphColumn + 100.0 * k;
    if (col.image()) {
      draw_attention_arrow(*col.image(),
                           {{x0, top + 6.5}, {x0 + 36, top + 6.5}}, weights[k],
                           1.0);
      draw_text(*col.image(), static_cast<int>(x0) + 42, top, labels[k], kNote,
                kScale);
    }
  }
  col.gap(kLine + kEntryGap);
}

}  // namespace

int frame_legend_width(const FrameLegend& legend) {
  return legend.max_agents > kOneColumnAgents ? 420 : 372;
}

int draw_frame_legend(Image* image, int x, int y, int width,
                      const FrameLegend& legend,
                      const std::vector<LegendAgentRow>& agents) {
  Column col(image, x, y, width);
  col.entry("agent (id)", [](Image& im, Point c) {
    draw_agent(im, c, kDiscRadius, 3, 0, 1);
  });
  const std::string goal_note = legend.scene ? legend.scene->goal_note() : "";
  if (!goal_note.empty()) {
    col.text(goal_note, kNote);
    col.gap(kEntryGap);
  }
  for (size_t a = 0; a < legend.action_names.size(); ++a) {
    col.entry("ring: " + legend.action_names[a], [a](Image& im, Point c) {
      draw_agent(im, c, kDiscRadius, 3, static_cast<int>(a), 1);
    });
  }
  if (legend.round >= 0) {
    col.entry("attention sender -> receiver", [](Image& im, Point c) {
      draw_attention_arrow(im, {{c.x - 16, c.y}, {c.x + 16, c.y}}, 1.0, 1.0);
    });
    draw_weight_scale(col);
    col.text("weights > " + fixed(legend.threshold, 2) + ", round " +
                 std::to_string(legend.round + 1) + " of " +
                 std::to_string(legend.rounds) + "; self not drawn",
             kNote);
    col.gap(kEntryGap);
  } else {
    col.text("no communication: no attention", kNote);
    col.gap(kEntryGap);
  }
  // Agents that move continuously may overlap without colliding.
  if (!legend.scene || !legend.scene->continuous_agents()) {
    col.entry("shared cell (collision)", [](Image& im, Point c) {
      im.draw_polyline({{c.x - 10, c.y - 10},
                        {c.x + 10, c.y - 10},
                        {c.x + 10, c.y + 10},
                        {c.x - 10, c.y + 10},
                        {c.x - 10, c.y - 10}},
                       3, kCollision);
    });
  }
  if (legend.scene) {
    for (const LegendSwatch& s : legend.scene->legend()) {
      col.entry(s.label, [&s](Image& im, Point c) {
        im.fill_rect(static_cast<int>(c.x) - 10, static_cast<int>(c.y) - 10,
                     static_cast<int>(c.x) + 11, static_cast<int>(c.y) + 11,
                     kSwatchBorder);
        im.fill_rect(static_cast<int>(c.x) - 9, static_cast<int>(c.y) - 9,
                     static_cast<int>(c.x) + 10, static_cast<int>(c.y) + 10,
                     s.fill);
      });
    }
  }
  col.gap(kEntryGap);
  // Predator-Prey agents have no goal: no goal column then.
  const bool goals =
      std::any_of(agents.begin(), agents.end(),
                  [](const LegendAgentRow& row) { return !row.goal.empty(); });
  col.text(goals ? "alive: id goal action p" : "alive: id action p", kText,
           /*indent=*/false);
  // Large teams get two columns, so that the legend stays about as tall as
  // the map.
  const int columns = legend.max_agents > kOneColumnAgents ? 2 : 1;
  const int per_column = (legend.max_agents + columns - 1) / columns;
  const int column_width = width / columns;
  const int table_top = col.y();
  for (size_t k = 0; k < agents.size(); ++k) {
    const LegendAgentRow& row = agents[k];
    std::string line = row.id < 10 ? " " : "";
    line += std::to_string(row.id);
    if (goals) line += " " + (row.goal.empty() ? "-" : row.goal);
    if (row.action >= 0) {
      const size_t a = static_cast<size_t>(row.action);
      line += " " + (a < legend.action_names.size() ? legend.action_names[a]
                                                    : std::to_string(a));
      std::string p = fixed(row.prob, 2);
      if (p.rfind("0.", 0) == 0) p.erase(0, 1);
      line += " " + p;
    }
    const int cx = x + static_cast<int>(k) / per_column * column_width;
    const int cy = table_top + static_cast<int>(k) % per_column * kTableLine;
    if (image) {
      image->fill_circle(cx + 6, cy + 6.5, 6, agent_color(row.id));
      draw_text(*image, cx + 18, cy, line, kText, kScale);
    }
  }
  // Reserve the rows of a full table so that every frame has the same size.
  col.gap(per_column * kTableLine);
  return col.height();
}

}  // namespace tarmac::viz
