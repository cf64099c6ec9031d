// Sequential colour map for heatmaps (matplotlib's viridis: perceptually
// uniform, readable in grey scale and by colour-blind readers).
#ifndef TARMAC_VIZ_COLORMAP_H_
#define TARMAC_VIZ_COLORMAP_H_

#include "tarmac/viz/image.h"

namespace tarmac::viz {

// The viridis colour at `t` in [0, 1] (clamped): dark purple at 0, yellow at
// 1, interpolated linearly between 9 samples of the original map.
Color viridis(double t);

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_COLORMAP_H_
