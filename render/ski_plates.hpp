#pragma once
/** The ski plates (course and mesh, speed and time, convergence, 3-D slope), drawn from a
 *  model::SkiResult only. */
#include <cairo.h>

#include <vector>

#include "model/ski_result.hpp"
#include "render/plate.hpp"

namespace optiline::render {

/** Course plate canvas, px. */
inline constexpr int kSkiCourseW = 1400, kSkiCourseH = 720;
/** Speed-and-time plate canvas, px. */
inline constexpr int kSkiSpeedW = 1400, kSkiSpeedH = 860;
/** Convergence plate canvas, px. */
inline constexpr int kSkiConvergenceW = 1400, kSkiConvergenceH = 640;
/** 3-D slope plate canvas, px. */
inline constexpr int kSkiSlope3dW = 1400, kSkiSlope3dH = 820;

/** Course, corridor, gates, every mesh node and both lines coloured by speed. */
void draw_ski_course(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px);

/** Speed and elapsed time against distance down the fall line, both lines, gate splits. */
void draw_ski_speed(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px);

/** Final time against mesh columns (r.convergence), like the paper's Table 1. */
void draw_ski_convergence(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px);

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
