#pragma once
/** The XC plates (map, bounding-rectangle tree and search, triangles, barogram, 3-D track),
 *  drawn from a model::XcScore only. */
#include <cairo.h>

#include <string>
#include <vector>

#include "model/xc_score.hpp"
#include "render/plate.hpp"

namespace optiline::render {

/** Map plate canvas, px. */
inline constexpr int kXcMapW = 1400, kXcMapH = 900;
/** Tree and search plate canvas, px. */
inline constexpr int kXcTreeW = 1400, kXcTreeH = 900;
/** Triangles plate canvas, px. */
inline constexpr int kXcTrianglesW = 1400, kXcTrianglesH = 780;
/** Barogram plate canvas, px. */
inline constexpr int kXcBarogramW = 1400, kXcBarogramH = 600;
/** 3-D track plate canvas, px. */
inline constexpr int kXcTrack3dW = 1400, kXcTrack3dH = 860;

/** Track on a local map projection with the best solution, scale bar and north arrow. */
void draw_xc_map(cairo_t* cr, const model::XcScore& s, int width_px, int height_px);

/** Bounding-rectangle tree levels and the boxes the branch and bound expanded vs pruned. */
void draw_xc_tree(cairo_t* cr, const model::XcScore& s, int width_px, int height_px);

/** Best flat and FAI triangles side by side with leg shares against the rule set's strictest
 *  shortest-leg share (the FAI condition). */
void draw_xc_triangles(cairo_t* cr, const model::XcScore& s, int width_px, int height_px);

/** Altitude against time with the turnpoint times. */
void draw_xc_barogram(cairo_t* cr, const model::XcScore& s, int width_px, int height_px);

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
