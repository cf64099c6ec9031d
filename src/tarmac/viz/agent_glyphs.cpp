#include "tarmac/viz/agent_glyphs.h"

#include <algorithm>
#include <cmath>

#include "tarmac/viz/font.h"

namespace tarmac::viz {
namespace {

constexpr Color kAgentColors[10] = {{31, 119, 180, 255},  {230, 120, 10, 255},
                                    {148, 103, 189, 255}, {140, 86, 75, 255},
                                    {205, 80, 160, 255},  {100, 100, 100, 255},
                                    {150, 150, 20, 255},  {20, 150, 165, 255},
                                    {40, 55, 140, 255},   {175, 125, 15, 255}};

constexpr Color kActionColors[5] = {{45, 45, 45, 255},
                                    {225, 25, 25, 255},
                                    {30, 90, 220, 255},
                                    {240, 150, 0, 255},
                                    {150, 40, 200, 255}};
constexpr Color kNoAction{200, 200, 200, 255};
constexpr int kBezierSamples = 32;

}  // namespace

Color agent_color(int id) { return kAgentColors[((id % 10) + 10) % 10]; }

Color action_color(int action) {
  if (action < 0) return kNoAction;
  return kActionColors[action % 5];
}

void draw_agent(Image& image, Point c, double radius, int id, int action,
                int scale) {
  const double ring =
      action <= 0 ? std::max(1.5, 0.07 * radius) : std::max(3.0, 0.28 * radius);
  image.fill_circle(c.x, c.y, radius, action_color(action));
  image.fill_circle(c.x, c.y, radius - ring, agent_color(id));
  const std::string label = std::to_string(id);
  // Glyphs have 7 rows above the baseline; centre those.
  const int x =
      static_cast<int>(std::lround(c.x - text_width(label, scale) / 2.0));
  const int y = static_cast<int>(std::lround(c.y - 7 * scale / 2.0));
  draw_text(image, x, y, label, kWhite, scale);
}

std::vector<Point> attention_arrow_path(Point from, Point to, double trim) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double d = std::hypot(dx, dy);
  if (d <= 2 * trim) return {};
  // Right of the travel direction in image coordinates (y down) is (-dy, dx).
  const double bend = 0.2 * d;
  const Point control{(from.x + to.x) / 2 - dy / d * bend,
                      (from.y + to.y) / 2 + dx / d * bend};
  std::vector<Point> path;
  for (int i = 0; i <= kBezierSamples; ++i) {
    const double t = static_cast<double>(i) / kBezierSamples, u = 1 - t;
    const Point p{u * u * from.x + 2 * u * t * control.x + t * t * to.x,
                  u * u * from.y + 2 * u * t * control.y + t * t * to.y};
    if (std::hypot(p.x - from.x, p.y - from.y) >= trim &&
        std::hypot(p.x - to.x, p.y - to.y) >= trim) {
      path.push_back(p);
    }
  }
  if (path.size() < 2) return {};
  return path;
}

void draw_attention_arrow(Image& image, const std::vector<Point>& path,
                          double weight, double scale) {
  const double w = std::clamp(weight, 0.0, 1.0);
  const double width = std::max(1.0, (1.0 + 4.0 * w) * scale);
  const auto alpha = static_cast<uint8_t>(std::lround(70 + 185 * w));
  image.draw_polyline_arrow(path, width, 2.2 * width + 4 * scale,
                            2.0 * width + 5 * scale,
                            kAttentionColor.with_alpha(alpha));
}

}  // namespace tarmac::viz
