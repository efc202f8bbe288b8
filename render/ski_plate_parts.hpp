#pragma once
/** What the ski plates (ski_*_plate.cpp) share, internal to render/: the canvases, the words and
 *  marks every ski plate uses, the strips of the course plate (ski_strips.cpp) and the plates'
 *  draw functions, one file per plate as for the XC plates. */
#include <cairo.h>

#include <optional>
#include <string>
#include <vector>

#include "model/ski_result.hpp"
#include "render/cairo/draw.hpp"
#include "render/cairo/label_placer.hpp"
#include "render/ski_plates.hpp"

namespace optiline::render::ski_parts {

using model::SkiNode;
using model::SkiResult;

/** Course plate canvas, px. */
inline constexpr int kSkiCourseW = 1400, kSkiCourseH = 720;
/** Speed-and-time plate canvas, px. */
inline constexpr int kSkiSpeedW = 1400, kSkiSpeedH = 860;
/** Convergence plate canvas, px. */
inline constexpr int kSkiConvergenceW = 1400, kSkiConvergenceH = 640;

/** What the no-elimination line is, in words (the paper's term means nothing to a coach). */
inline constexpr const char* kIdealShort = "ideal line ignoring turn losses";
inline constexpr const char* kIdealNote =
    "ideal line ignoring turn losses: a lower bound, not skiable";

/** A time in seconds with two decimals, or "(none feasible)". */
inline std::string seconds(const std::optional<double>& t) {
  return t ? format_fixed(*t, 2) + " s" : std::string("(none feasible)");
}

/** Speeds on ski plates are in km/h, as in the report's tables (coaches read km/h). */
inline constexpr double kKmhPerMps = 3.6;

/** The start of the course: a triangle pointing down the fall line, on the plate and in its
 *  legend. */
inline constexpr MarkStyle kStartMark{palette::kGood, LegendMark::kTriangleRight, 6};

/** Where the optimal line skids: a ring on the line, one legend entry for all of them. */
inline constexpr MarkStyle kSkidMark{palette::kInk, LegendMark::kRing, 8};

/** Whether the line skids at a gate: the model's verdict, decided here only (the carved-turn
 *  check, src/ski/README.md §Carved-turn check, sets `carvable`). */
inline bool skids(const model::SkiGateTurn& turn) { return turn.radius_m && !turn.carvable; }

/** The optimal and the ideal line on the speed-and-time plate: the ideal drawn dashed and
 *  thinner on top, so it shows where the two coincide. */
inline constexpr MarkStyle kOptimalSeries{palette::kBest, LegendMark::kLine, 3.2};
inline constexpr MarkStyle kIdealSeries{palette::kReference, LegendMark::kDashed, 1.8};

/** One strip of the course plate: a stretch of the fall line drawn at true scale. */
struct Strip {
  Axes axes;          // data x = course y (down the fall line), data y = course x (across)
  double y_from = 0;  // course y range of the strip, m
  double y_to = 0;
};

/** Strokes a line coloured by its speed on the scale [v_min, v_max] km/h, over a casing (dashed
 *  and white-cased for the ideal line). */
void stroke_speed_line(cairo_t* cr, const Axes& a, const std::vector<SkiNode>& line, double v_min,
                       double v_max, double width, bool dashed);

/** Splits the course into 1-4 strips stacked vertically, choosing the count that gives the
 *  largest true-scale drawing, so a long course keeps 128 mesh columns legible. */
std::vector<Strip> layout_strips(const SkiResult& r, const Frame& area, double below_px);

/** Draws one strip: corridor, gate lines and poles, mesh nodes, both lines and their labels;
 *  `last` carries the axis labels. */
void draw_strip(cairo_t* cr, const SkiResult& r, const Strip& s, bool last, double v_min,
                double v_max);

/** Course, corridor, gates, every mesh node and both lines coloured by speed. */
void draw_ski_course(cairo_t* cr, const SkiResult& r, int width_px, int height_px);

/** Speed and elapsed time against distance down the fall line, both lines, gate splits. */
void draw_ski_speed(cairo_t* cr, const SkiResult& r, int width_px, int height_px);

/** Final time against mesh columns (r.convergence), like the paper's Table 1. */
void draw_ski_convergence(cairo_t* cr, const SkiResult& r, int width_px, int height_px);

}  // namespace optiline::render::ski_parts
