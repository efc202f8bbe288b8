#pragma once
/** What the coaching plates (run_plates.cpp, run_compare_plate.cpp, run_gate_zoom_plate.cpp)
 *  share, internal to render/: the runs' marks and legend, the charts against the distance down
 *  the course, and figures with their uncertainty in words. */
#include <cairo.h>

#include <optional>
#include <string>
#include <vector>

#include "model/ski_result.hpp"
#include "render/cairo/draw.hpp"

namespace optiline::render::run_parts {

/** The optimal line on the coaching plates, and its legend entry. */
inline constexpr MarkStyle kOptimalStyle{palette::kInk, LegendMark::kLine, 3.6};

/** Run i's line on the plates, and its legend entry. */
MarkStyle run_style(std::size_t i);

/** "12.34 s". */
std::string secs(double t);

/** "+0.12 s" / "−0.12 s". */
std::string signed_secs(double t);

/** "+0.12 ± 0.03 s", and ", within noise" where model::within_noise says so. */
std::string signed_secs_sigma(double t, const std::optional<double>& sigma);

/** The places of the runs of `r` in rank order (ties keep the result's order): the order of
 *  every legend and of the bars in every group. */
std::vector<std::size_t> rank_order(const model::SkiResult& r);

/** The legend of the runs: one entry per run, in rank order, with its time. */
std::vector<LegendItem> run_legend(const model::SkiResult& r, bool with_optimal);

/** Dashed gate verticals (drawn in the frame's clip, under the traces). */
void gate_verticals(cairo_t* cr, const Axes& a, const model::SkiResult& r);

/** The gate verticals and the zero line of a delta plot, under its traces (in the frame's
 *  clip). */
void delta_background(cairo_t* cr, const Axes& a, const model::SkiResult& r);

/** The gate numbers above the frame (outside its clip, so drawn once). */
void gate_numbers(cairo_t* cr, const Axes& a, const model::SkiResult& r);

/** Strokes a polyline in canvas coordinates. */
void stroke_xy(cairo_t* cr, const std::vector<double>& xs, const std::vector<double>& ys,
               const MarkStyle& style, double alpha = 1);

/** Room right of a chart's frame for a legend drawn right-aligned at the canvas edge, px. */
double right_margin(cairo_t* cr, const std::vector<LegendItem>& legend);

/** Draws the axes of a chart against y down the fall line (start to finish), `right` px kept
 *  right of the frame, values `lo`..`hi` on the vertical axis; returns them for plotting. */
Axes fall_line_axes(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px,
                    double right, double lo, double hi, const std::string& y_label);

/** A vertical error bar of +-kNoiseSigmas sigma about (x, y_value) on axes `a`, with caps. */
void error_bar(cairo_t* cr, const Axes& a, double x_px, double value, double sigma, Rgb color);

}  // namespace optiline::render::run_parts
