#pragma once
/** The XC plates (map, bounding-rectangle tree and search, triangles, barogram, 3-D track),
 *  drawn from a model::XcScore only. */
#include <string>
#include <vector>

#include "model/xc_score.hpp"
#include "render/plate.hpp"

namespace optiline::render {

/** The best-scoring found FAI triangle (`fai`; model::is_fai_triangle) or flat triangle, or
 *  null. */
const model::XcSolution* best_triangle(const model::XcScore& s, bool fai);

/** The plates of one score, in report order; `prefix` starts each plate id. The tree plate is
 *  included only when the score holds a search trace. */
std::vector<Plate> xc_plates(const model::XcScore& s, const std::string& prefix);

}  // namespace optiline::render
