#include <string>
#include <vector>

#include "tarmac/util/params.h"
#include "tarmac/viz/scene.h"

namespace tarmac::viz {
namespace {

constexpr Color kGround{236, 232, 220, 255};
constexpr Color kGridLine{190, 185, 170, 255};
constexpr Color kPrey{230, 120, 20, 255};
constexpr Color kFrozen{40, 120, 230, 255};
constexpr Color kGateOpen{30, 170, 60, 255};
constexpr Color kGateClosed{120, 120, 120, 255};

class PredatorPreyScene : public SceneDrawer {
 public:
  explicit PredatorPreyScene(const ReplayHeader& header)
      : rows_(header.rows), cols_(header.cols) {
    try {
      predators_ = header.scene.at("predators").get<int>();
      vision_ = header.scene.at("vision").get<int>();
      const auto prey = header.scene.at("prey").get<std::vector<int>>();
      if (prey.size() == 2) {
        prey_row_ = prey[0];
        prey_col_ = prey[1];
      }
    } catch (const nlohmann::json::exception& e) {
      throw InputError(std::string("predator_prey replay scene: ") + e.what());
    }
    if (prey_row_ < 0 || prey_row_ >= rows_ || prey_col_ < 0 ||
        prey_col_ >= cols_) {
      throw InputError(
          "predator_prey replay scene: prey must be a cell of "
          "the " +
          std::to_string(rows_) + "x" + std::to_string(cols_) + " grid");
    }
  }

  void draw_map(Image& image, const GridFrame& f) const override {
    image.fill_rect(f.x0, f.y0, f.x0 + f.width(), f.y0 + f.height(), kGround);
    draw_outlines(image, f);
    // The prey: a diamond filling most of its cell, visible around the
    // predators that sit on it.
    const Point c = f.center(prey_row_, prey_col_);
    const double s = 0.47 * f.cell;
    image.fill_polygon(
        {{c.x, c.y - s}, {c.x + s, c.y}, {c.x, c.y + s}, {c.x - s, c.y}},
        kPrey);
  }

  void draw_outlines(Image& image, const GridFrame& f) const override {
    for (int k = 1; k < cols_; ++k) {
      const double x = f.x0 + k * f.cell - 0.5;
      image.draw_line(x, f.y0, x, f.y0 + f.height() - 1, 1, kGridLine);
    }
    for (int k = 1; k < rows_; ++k) {
      const double y = f.y0 + k * f.cell - 0.5;
      image.draw_line(f.x0, y, f.x0 + f.width() - 1, y, 1, kGridLine);
    }
  }

  void draw_agent_marks(Image& image, const GridFrame& f,
                        const ReplayAgent* agent, Point c,
                        double radius) const override {
    if (agent == nullptr) return;
    if (agent->observation.is_object() &&
        agent->observation.value("frozen", false)) {
      const double s = radius + 3;
      image.draw_polyline({{c.x - s, c.y - s},
                           {c.x + s, c.y - s},
                           {c.x + s, c.y + s},
                           {c.x - s, c.y + s},
                           {c.x - s, c.y - s}},
                          3, kFrozen);
    }
    if (!agent->gate_open) return;
    // The gate dot sits on the disc's upper left, inside the cell.
    const double r = std::max(3.0, 0.12 * f.cell);
    const Point d{c.x - radius, c.y - radius};
    if (*agent->gate_open) {
      image.fill_circle(d.x, d.y, r, kGateOpen);
    } else {
      image.fill_circle(d.x, d.y, r, kWhite);
      image.draw_polyline({{d.x - r, d.y - r}, {d.x + r, d.y + r}}, 2,
                          kGateClosed);
      image.draw_polyline({{d.x - r, d.y + r}, {d.x + r, d.y - r}}, 2,
                          kGateClosed);
    }
  }

  std::vector<LegendSwatch> legend() const override {
    return {{kPrey, "prey (diamond)"},
            {kFrozen, "frame: predator frozen on the prey"},
            {kGateOpen, "dot: gate open (message sent)"},
            {kGateClosed, "cross: gate closed, no arrows from it"}};
  }

  std::string goal_note() const override { return ""; }

  std::string title() const override {
    return "predator_prey " + std::to_string(rows_) + "x" +
           std::to_string(cols_) + " vision " + std::to_string(vision_);
  }

 private:
  int rows_, cols_;
  int predators_ = 0;
  int vision_ = 0;
  int prey_row_ = -1, prey_col_ = -1;
};

}  // namespace

std::unique_ptr<SceneDrawer> make_predator_prey_scene_drawer(
    const ReplayHeader& header) {
  return std::make_unique<PredatorPreyScene>(header);
}

}  // namespace tarmac::viz
