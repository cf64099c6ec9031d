// Heatmaps over an environment's grid (paper Figure 4a/4b): cells with data
// coloured by viridis and labelled with their value, the map (roads,
// junctions) drawn by the SceneDrawer where there is no data and as outlines
// on top, a title, and a colour bar with ticks.
#ifndef TARMAC_VIZ_HEATMAP_H_
#define TARMAC_VIZ_HEATMAP_H_

#include <string>
#include <vector>

#include "tarmac/viz/image.h"
#include "tarmac/viz/scene.h"

namespace tarmac::viz {

// What a heatmap shows.
struct HeatmapSpec {
  std::string title;
  std::string note;         // smaller line under the title ("" for none)
  std::string value_label;  // colour bar label
  int rows = 0;
  int cols = 0;
  std::vector<double> values;  // row-major; NaN where there is no data
};

// Renders `spec` over `scene`'s map with `cell` pixels per cell (0: the
// default_cell_size()). The colour scale runs from 0 to the nice round value
// at or above the largest value (1 if there is no positive value). Throws
// std::invalid_argument if values does not hold rows x cols entries. If
// `grid` is given it receives where the cells were drawn.
Image render_heatmap(const HeatmapSpec& spec, const SceneDrawer& scene,
                     int cell = 0, GridFrame* grid = nullptr);

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_HEATMAP_H_
