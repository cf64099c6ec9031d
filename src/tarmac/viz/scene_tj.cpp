#include <algorithm>
#include <string>
#include <vector>

#include "tarmac/util/params.h"
#include "tarmac/viz/scene.h"

namespace tarmac::viz {
namespace {

constexpr Color kOffRoad{233, 238, 226, 255};
constexpr Color kRoad{196, 196, 196, 255};
constexpr Color kJunction{165, 165, 180, 255};
constexpr Color kLaneMark{232, 232, 232, 255};
constexpr Color kGridLine{255, 255, 255, 150};
constexpr Color kJunctionOutline{70, 70, 90, 255};

class TrafficJunctionScene : public SceneDrawer {
 public:
  explicit TrafficJunctionScene(const ReplayHeader& header)
      : rows_(header.rows), cols_(header.cols) {
    try {
      difficulty_ = header.scene.at("difficulty").get<std::string>();
      cells_ = header.scene.at("cells").get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(std::string("traffic_junction replay scene: ") +
                       e.what());
    }
    bool ok = static_cast<int>(cells_.size()) == rows_;
    for (const auto& row : cells_)
      ok = ok && static_cast<int>(row.size()) == cols_;
    if (!ok) {
      throw InputError("traffic_junction replay scene: cells must be " +
                       std::to_string(rows_) + " rows of " +
                       std::to_string(cols_) + " codes");
    }
  }

  void draw_map(Image& image, const GridFrame& f) const override {
    image.fill_rect(f.x0, f.y0, f.x0 + f.width(), f.y0 + f.height(), kOffRoad);
    for (int r = 0; r < rows_; ++r) {
      for (int c = 0; c < cols_; ++c) {
        const char code = cells_[r][c];
        if (code == '.') continue;
        const int x = f.x0 + c * f.cell, y = f.y0 + r * f.cell;
        image.fill_rect(x, y, x + f.cell, y + f.cell,
                        code == 'J' ? kJunction : kRoad);
        const int dir = direction(code);
        if (dir >= 0)
          draw_chevron(image, f.center(r, c), dir, f.cell, kLaneMark);
      }
    }
    // Cell borders help reading positions off the map.
    for (int c = 1; c < cols_; ++c) {
      const double x = f.x0 + c * f.cell - 0.5;
      image.draw_line(x, f.y0, x, f.y0 + f.height() - 1, 1, kGridLine);
    }
    for (int r = 1; r < rows_; ++r) {
      const double y = f.y0 + r * f.cell - 0.5;
      image.draw_line(f.x0, y, f.x0 + f.width() - 1, y, 1, kGridLine);
    }
  }

  void draw_outlines(Image& image, const GridFrame& f) const override {
    for (int r = 0; r < rows_; ++r) {
      for (int c = 0; c < cols_; ++c) {
        if (cells_[r][c] != 'J') continue;
        const double x0 = f.x0 + c * f.cell + 0.5, y0 = f.y0 + r * f.cell + 0.5;
        const double x1 = x0 + f.cell - 2, y1 = y0 + f.cell - 2;
        image.draw_polyline({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}},
                            2, kJunctionOutline);
      }
    }
  }

  std::vector<LegendSwatch> legend() const override {
    return {{kRoad, "road (marks: lane direction)"},
            {kJunction, "junction"},
            {kOffRoad, "off-road"}};
  }

  std::string goal_note() const override {
    return "corner label: route turns, S straight, R right, L left";
  }

  std::string title() const override {
    return "traffic_junction " + difficulty_;
  }

 private:
  static constexpr double kDx[4] = {0, 1, 0, -1};  // N E S W
  static constexpr double kDy[4] = {-1, 0, 1, 0};

  static int direction(char code) {
    switch (code) {
      case 'N':
        return 0;
      case 'E':
        return 1;
      case 'S':
        return 2;
      case 'W':
        return 3;
      default:
        return -1;
    }
  }

  // A small "V" pointing in direction `dir`, centred on `c`.
  static void draw_chevron(Image& image, Point c, int dir, int cell,
                           Color color) {
    const double dx = kDx[dir], dy = kDy[dir], s = 0.12 * cell;
    const Point tip{c.x + dx * s, c.y + dy * s};
    const Point left{c.x - dx * s - dy * s, c.y - dy * s + dx * s};
    const Point right{c.x - dx * s + dy * s, c.y - dy * s - dx * s};
    image.draw_polyline({left, tip, right}, std::max(1.5, 0.06 * cell), color);
  }

  int rows_, cols_;
  std::string difficulty_;
  std::vector<std::string> cells_;
};

}  // namespace

std::unique_ptr<SceneDrawer> make_traffic_junction_scene_drawer(
    const ReplayHeader& header) {
  return std::make_unique<TrafficJunctionScene>(header);
}

}  // namespace tarmac::viz
