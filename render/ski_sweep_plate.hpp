#pragma once
/** The sweep plate: time and maximum speed of a course's best line against a swept course
 *  field, drawn from a model::SkiSweep only. */
#include "model/ski_sweep.hpp"
#include "render/plate.hpp"

namespace optiline::render {

/** The sweep plate (id "ski-sweep"). */
Plate ski_sweep_plate(const model::SkiSweep& sweep);

}  // namespace optiline::render
