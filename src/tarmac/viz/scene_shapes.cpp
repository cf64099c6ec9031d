#include <algorithm>
#include <string>
#include <vector>

#include "tarmac/util/params.h"
#include "tarmac/viz/scene.h"

namespace tarmac::viz {
namespace {

constexpr Color kBackground{215, 215, 215, 255};
constexpr Color kCellLine{160, 160, 160, 255};

class ShapesScene : public SceneDrawer {
 public:
  explicit ShapesScene(const ReplayHeader& header)
      : rows_(header.rows), cols_(header.cols) {
    std::vector<std::string> image;
    try {
      cells_ = header.scene.at("cells").get<int>();
      image = header.scene.at("image").get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(std::string("shapes replay scene: ") + e.what());
    }
    bool ok = static_cast<int>(image.size()) == rows_ && cells_ > 0;
    for (const std::string& row : image) {
      ok = ok && static_cast<int>(row.size()) == 6 * cols_ &&
           row.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos;
    }
    if (!ok) {
      throw InputError("shapes replay scene: image must be " +
                       std::to_string(rows_) + " rows of " +
                       std::to_string(cols_) + " rrggbb hex pixels");
    }
    for (const std::string& row : image) {
      for (int c = 0; c < cols_; ++c) {
        const auto channel = [&](int ch) {
          return static_cast<uint8_t>(
              std::stoi(row.substr(6 * c + 2 * ch, 2), nullptr, 16));
        };
        const Color px{channel(0), channel(1), channel(2), 255};
        // Shape colours keep one channel near full strength, so only the
        // background is this dark.
        const bool dark = std::max({px.r, px.g, px.b}) < 13;
        pixels_.push_back(dark ? kBackground : px);
      }
    }
  }

  void draw_map(Image& image, const GridFrame& f) const override {
    for (int r = 0; r < rows_; ++r) {
      for (int c = 0; c < cols_; ++c) {
        const int x = f.x0 + c * f.cell, y = f.y0 + r * f.cell;
        image.fill_rect(x, y, x + f.cell, y + f.cell, pixels_[r * cols_ + c]);
      }
    }
    draw_outlines(image, f);
  }

  // The image's shape cells, so that "which shape" is easy to read.
  void draw_outlines(Image& image, const GridFrame& f) const override {
    const int step = std::max(1, rows_ / cells_);
    for (int k = 1; k < cells_; ++k) {
      const double x = f.x0 + k * step * f.cell - 0.5;
      const double y = f.y0 + k * step * f.cell - 0.5;
      image.draw_line(x, f.y0, x, f.y0 + f.height() - 1, 1, kCellLine);
      image.draw_line(f.x0, y, f.x0 + f.width() - 1, y, 1, kCellLine);
    }
  }

  std::vector<LegendSwatch> legend() const override {
    return {{kBackground, "image background (black in the image)"},
            {kCellLine, "lines: the image's shape cells"}};
  }

  std::string goal_note() const override {
    return "corner label: the agent's goal (shape attributes)";
  }

  std::string title() const override {
    return "shapes " + std::to_string(rows_) + "x" + std::to_string(cols_);
  }

 private:
  int rows_, cols_;
  int cells_ = 1;
  std::vector<Color> pixels_;  // [row][col]
};

}  // namespace

std::unique_ptr<SceneDrawer> make_shapes_scene_drawer(
    const ReplayHeader& header) {
  return std::make_unique<ShapesScene>(header);
}

}  // namespace tarmac::viz
