#pragma once
/** The XC plates (map, bounding-rectangle tree and search, triangles, barogram, 3-D track),
 *  drawn from a model::XcScore only. */
#include <string>
#include <vector>

#include "model/xc_score.hpp"
#include "render/plate.hpp"

namespace optiline::render {

/** The strictest shortest-leg share any triangle type of the score's rule set demands (the FAI
 *  condition, 28% in every built-in set), %; 0 when no triangle type sets one. */
double strictest_min_leg_percent(const model::XcScore& s);

/** The best-scoring found triangle whose rule demands that strictest share (`strict`, the FAI
 *  triangles) or a looser one (the flat triangles), or null. */
const model::XcSolution* best_triangle(const model::XcScore& s, bool strict);

/** The plates of one score, in report order; `prefix` starts each plate id. The tree plate is
 *  included only when the score holds a search trace. */
std::vector<Plate> xc_plates(const model::XcScore& s, const std::string& prefix);

}  // namespace optiline::render
