#pragma once
/** The sweep plate: time and maximum speed of a course's best line against a swept course
 *  field, drawn from a model::SkiSweep only. */
#include <cairo.h>

#include "model/ski_sweep.hpp"
#include "render/plate.hpp"

namespace optiline::render {

/** Sweep plate canvas, px. */
inline constexpr int kSkiSweepW = 1400, kSkiSweepH = 900;

/** Two panels against the first axis's value: best time (top) and maximum speed (bottom), one
 *  series per combination of the other axes' values; invalid or infeasible variants are gaps,
 *  marked on the axis. */
void draw_ski_sweep(cairo_t* cr, const model::SkiSweep& sweep, int width_px, int height_px);

/** The sweep plate (id "ski-sweep"). */
Plate ski_sweep_plate(const model::SkiSweep& sweep);

}  // namespace optiline::render
