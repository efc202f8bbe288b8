#pragma once
/** The 3-D XC plate: the track in space with a curtain down to the lowest altitude, the best
 *  solution's legs on the ground and its turnpoints as poles, rendered off-screen
 *  (offscreen_context.hpp) and framed by Cairo text. */
#include <memory>
#include <string>

#include "model/xc_score.hpp"
#include "render/plate.hpp"

namespace optiline::render {

/** The 3-D track plate of a score (rendered on first draw, then reused for PNG and SVG). */
Plate track_3d_plate(std::shared_ptr<const model::XcScore> score, const std::string& id);

}  // namespace optiline::render
