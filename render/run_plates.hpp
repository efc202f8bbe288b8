#pragma once
/** The coaching plates: athletes' runs against the optimal line (course view, time gained and
 *  lost, speed, where the time went), drawn from model::SkiResult::runs only. */
#include <cairo.h>

#include <memory>
#include <string>
#include <vector>

#include "model/ski_result.hpp"
#include "render/cairo/draw.hpp"
#include "render/plate.hpp"

namespace optiline::render {

/** Runs on the course plate canvas, px. */
inline constexpr int kRunsCourseW = 1400, kRunsCourseH = 640;
/** Delta-time, speed and time-loss plate canvases, px. */
inline constexpr int kRunsChartW = 1400, kRunsChartH = 660;

/** The colour of run i (never the optimal line's). */
Rgb run_color(std::size_t i);

/** Top view at true scale: gates, the optimal line and every run in its colour; missed gates
 *  marked where the run crossed the gate line. */
void draw_runs_course(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px);

/** Time behind (+) or ahead of (-) the optimal line at every row, against y (a delta trace). */
void draw_runs_delta(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px);

/** Speed of every run and of the optimal line against y, km/h. */
void draw_runs_speed(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px);

/** The ground's height and grade along the optimal line and each run, against y (terrain
 *  courses only: model::SkiResult::terrain; run_profile_plate.cpp). */
void draw_runs_profile(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px);

/** Time lost per sector, split into the line and the skiing, per run. */
void draw_runs_loss(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px);

/** Two runs head to head (model::SkiResult::comparison, --compare): B's time minus A's along
 *  the course, at each gate with its uncertainty, and per sector (run_compare_plate.cpp). */
void draw_runs_compare(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px);

/** Every gate up close at true scale on a half-metre grid: the optimal line, each run's path
 *  and crossing, and its distance from the pole (run_gate_zoom_plate.cpp). */
void draw_runs_gate_zoom(cairo_t* cr, const model::SkiResult& r, int width_px, int height_px);

/** The gate zoom plate's canvas height for the course's gates, px (its width: kRunsChartW). */
int runs_gate_zoom_height(const model::SkiResult& r);

/** The coaching plates of a result with runs (none without). */
std::vector<Plate> run_plates(std::shared_ptr<const model::SkiResult> r, const std::string& prefix);

}  // namespace optiline::render
