// A palette of distinguishable colours for plot series (Tableau 10).
#ifndef TARMAC_VIZ_PALETTE_H_
#define TARMAC_VIZ_PALETTE_H_

#include <cstddef>

#include "tarmac/viz/image.h"

namespace tarmac::viz {

// Number of distinct colours in the palette.
inline constexpr size_t kPaletteSize = 10;

// The i-th palette colour (opaque); indices wrap around after kPaletteSize.
Color palette_color(size_t i);

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_PALETTE_H_
