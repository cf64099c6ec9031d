#include "tarmac/viz/colormap.h"

#include <algorithm>
#include <cmath>

namespace tarmac::viz {
namespace {

// viridis at 0, 1/8, ..., 1.
constexpr Color kViridis[9] = {
    {68, 1, 84, 255},    {71, 44, 122, 255},  {59, 81, 139, 255},
    {44, 113, 142, 255}, {33, 144, 141, 255}, {39, 173, 129, 255},
    {92, 200, 99, 255},  {170, 220, 50, 255}, {253, 231, 37, 255}};

uint8_t lerp(uint8_t a, uint8_t b, double f) {
  return static_cast<uint8_t>(std::lround(a + (b - a) * f));
}

}  // namespace

Color viridis(double t) {
  const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 8;
  const int i = std::min(7, static_cast<int>(x));
  const double f = x - i;
  const Color& a = kViridis[i];
  const Color& b = kViridis[i + 1];
  return {lerp(a.r, b.r, f), lerp(a.g, b.g, f), lerp(a.b, b.b, f), 255};
}

}  // namespace tarmac::viz
