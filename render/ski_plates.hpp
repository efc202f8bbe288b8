#pragma once
/** The ski plates (course and mesh, speed and time, convergence, 3-D slope), drawn from a
 *  model::SkiResult only. */
#include <string>
#include <vector>

#include "model/ski_result.hpp"
#include "render/cairo/draw.hpp"
#include "render/plate.hpp"

namespace optiline::render {

/** The colour of a gate's pole and its labels: red passed on the left, blue on the right, ink
 *  for a gate passed through. */
Rgb pole_color(model::SkiGatePass pass);

/** Speed arriving at a node (before its turn penalty); results without that field give the
 *  node's speed. */
double arrival_speed(const model::SkiNode& n);

/** The node of `line` closest to the fall-line position `y` (a gate row is a mesh row, so the
 *  node lies on it), or null for an empty line. */
const model::SkiNode* node_at_y(const std::vector<model::SkiNode>& line, double y);

/** The plates of one ski result, in report order; `prefix` starts each plate id. The
 *  convergence plate is included only when the result holds a convergence sequence. */
std::vector<Plate> ski_plates(const model::SkiResult& r, const std::string& prefix);

}  // namespace optiline::render
