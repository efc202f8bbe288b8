// The terrain grid of the result (surface_grid.hpp).
#include "ski/surface_grid.hpp"

#include <algorithm>
#include <cmath>

namespace optiline::ski {

model::SkiTerrainGrid plate_grid(const Surface& s) {
  const double w = (s.cols() - 1) * s.dx_m(), h = (s.rows() - 1) * s.dy_m();
  // Square cells: the plates' hillshade and contours read the grid as a map. The longer side
  // takes at most kSkiTerrainGridMaxNodes nodes, and no cell is finer than the solver's.
  const double step =
      std::max({std::max(w, h) / (model::kSkiTerrainGridMaxNodes - 1), s.dx_m(), s.dy_m()});
  model::SkiTerrainGrid g;
  g.cols = std::max(2, static_cast<int>(std::ceil(w / step - 1e-9)) + 1);
  g.rows = std::max(2, static_cast<int>(std::ceil(h / step - 1e-9)) + 1);
  g.x0_m = s.x0_m();
  g.y0_m = s.y0_m();
  g.dx_m = w / (g.cols - 1);
  g.dy_m = h / (g.rows - 1);
  g.base_m = s.base_m();
  g.z_m.reserve(static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows));
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const double z = s.at(g.x0_m + c * g.dx_m, g.y0_m + r * g.dy_m).z_m;
      g.z_m.push_back(std::round(z * 100) / 100);
    }
  }
  return g;
}

}  // namespace optiline::ski
