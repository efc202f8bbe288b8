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

/** A result's speed colour scale, km/h. */
struct SpeedScale {
  double lo_kmh = 0;   ///< colour map's low end, km/h
  double hi_kmh = 10;  ///< colour map's high end, km/h
};

/** The one speed colour scale of a result: 0 to a nice km/h value at or above both lines' top
 *  speed (0-10 km/h without a line). Every plate that colours by speed (course, 3-D slope)
 *  uses it, so one colour means one speed across the result's plates. */
SpeedScale speed_scale(const model::SkiResult& r);

/** The node of `line` closest to the fall-line position `y` (a gate row is a mesh row, so the
 *  node lies on it), or null for an empty line. */
const model::SkiNode* node_at_y(const std::vector<model::SkiNode>& line, double y);

/** The plates of one ski result, in report order; `prefix` starts each plate id. The
 *  convergence plate is included only when the result holds a convergence sequence. */
std::vector<Plate> ski_plates(const model::SkiResult& r, const std::string& prefix);

}  // namespace optiline::render
