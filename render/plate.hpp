#pragma once
/** A plate: one fixed-size figure with a draw function. PNG and SVG are both produced from the
 *  same draw function, so the two can never disagree. */
#include <cairo.h>

#include <functional>
#include <string>
#include <vector>

#include "render/cairo/cairo_handles.hpp"

namespace optiline::render {

/** How a plate is drawn: Cairo vector drawing, or a 3-D scene rendered off-screen (OpenGL) and
 *  drawn in as an image (slower, with its own golden tolerance; the report embeds its PNG). */
enum class PlateKind { k2d, k3d };

/** One plate of a result. */
struct Plate {
  std::string id;                      ///< file stem, e.g. "ski-course"
  std::string title;                   ///< caption in the report
  std::string description;             ///< one sentence for the report: what the reader sees
  int width_px = 0;                    ///< fixed canvas width, px
  int height_px = 0;                   ///< fixed canvas height, px
  std::function<void(cairo_t*)> draw;  ///< draws onto a context of the canvas size
  PlateKind kind = PlateKind::k2d;     ///< how `draw` draws (a 3-D plate is embedded as PNG)
};

/** Renders a plate into PNG bytes (RGB24 on white). Throws core::OutputError. */
std::string render_png(const Plate& plate);

/** Renders a plate into SVG 1.1 text (px units), ids renumbered per file (renumber_svg_ids),
 *  so the bytes never depend on what was rendered before. Throws core::OutputError. */
std::string render_svg(const Plate& plate);

/** Cairo's SVG text with its process-wide surface and image ids ("surface345") renumbered
 *  from 1 in order of first appearance, so equal drawings give equal bytes. */
std::string renumber_svg_ids(const std::string& svg);

/** Renders a plate onto a new ARGB32 image surface, owned by the caller (used by the PNG writer
 *  and tests). Throws core::OutputError. */
SurfacePtr render_image(const Plate& plate);

}  // namespace optiline::render
