#pragma once
/** The 3-D ski plate: the inclined slope as a wedge of snow, gates, both lines coloured by
 *  speed, rendered off-screen (offscreen_context.hpp) and framed by Cairo text. */
#include <memory>
#include <string>

#include "model/ski_result.hpp"
#include "render/plate.hpp"

namespace optiline::render {

/** The 3-D slope plate of a result (rendered on first draw, then reused for PNG and SVG). */
Plate slope_3d_plate(std::shared_ptr<const model::SkiResult> result, const std::string& id);

}  // namespace optiline::render
