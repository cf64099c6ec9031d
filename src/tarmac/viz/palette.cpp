#include "tarmac/viz/palette.h"

namespace tarmac::viz {
namespace {

constexpr Color kPalette[kPaletteSize] = {
    {31, 119, 180, 255},  {255, 127, 14, 255},  {44, 160, 44, 255},
    {214, 39, 40, 255},   {148, 103, 189, 255}, {140, 86, 75, 255},
    {227, 119, 194, 255}, {127, 127, 127, 255}, {188, 189, 34, 255},
    {23, 190, 207, 255}};

}  // namespace

Color palette_color(size_t i) { return kPalette[i % kPaletteSize]; }

}  // namespace tarmac::viz
