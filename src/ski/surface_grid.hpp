#pragma once
/** The terrain grid a result carries for the plates (model::SkiTerrainGrid, src/ski/README.md
 *  §Terrain): the solver's ground, decimated. */
#include "model/ski_result.hpp"
#include "ski/surface.hpp"

namespace optiline::ski {

/** The ground `s` on square cells over its whole extent, at most model::kSkiTerrainGridMaxNodes
 *  nodes a side (never finer than the sampling), heights bilinear from `s` and rounded to the cm
 *  so the JSON stays short and the same ground gives the same bytes. */
model::SkiTerrainGrid plate_grid(const Surface& s);

}  // namespace optiline::ski
