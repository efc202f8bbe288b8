#pragma once
/** What the 3-D plates share: their layout (the plate header, the scene, a side panel for the
 *  colour bar and legend), the GL state every scene starts from, and a plate whose off-screen
 *  scene is rendered on its first draw and kept for later draws (its PNG and SVG). */
#include <cairo.h>

#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "render/cairo/draw.hpp"
#include "render/gl/offscreen_context.hpp"
#include "render/gl/scene.hpp"
#include "render/plate.hpp"

namespace optiline::render::gl {

/** Height of the plate header above the scene, px. */
inline constexpr double kHeaderPx = 72;
/** Width of the side panel (colour bar, legend) to the right of the scene, px: the legend never
 *  covers the scene. */
inline constexpr int kSidePanelPx = 290;
/** Scenes are drawn at this many times the plate's pixels and box-filtered down (OSMesa has no
 *  MSAA); GL line widths are multiplied by it. */
inline constexpr int kSupersample = 2;

/** Starts a scene seen by `camera` on a new current context of the camera's viewport, supersampled:
 *  cleared to white, depth-tested (GL_LEQUAL), smooth-shaded, unlit, alpha-blended, with the
 *  camera's matrices loaded. */
std::unique_ptr<OffscreenContext> begin_scene(const Camera& camera);

/** The finished scene, box-filtered down to the camera's viewport. */
Image finish_scene(OffscreenContext& context);

/** Paints a scene below the header of a `width_px` x `height_px` canvas; returns the scene's
 *  frame on the canvas (the area for its labels). */
Frame paint_scene(cairo_t* cr, const Image& scene, int width_px, int height_px);

/** Left edge of the side panel's content on a canvas `width_px` wide. */
inline double side_panel_x(int width_px) { return width_px - kSidePanelPx + 24.0; }

/** A 3-D plate with the given id, text and canvas: on its first draw, `render(scene_w, scene_h)`
 *  renders the scene's view (the canvas less the header and the side panel), and every draw calls
 *  `frame(cr, view)` to paint the view and its Cairo text. */
template <class View>
Plate cached_scene_plate(std::string id, std::string title, std::string description, int width_px,
                         int height_px, std::function<View(int scene_w, int scene_h)> render,
                         std::function<void(cairo_t*, const View&)> frame) {
  auto cache = std::make_shared<std::unique_ptr<View>>();
  const int scene_w = width_px - kSidePanelPx;
  const int scene_h = height_px - static_cast<int>(kHeaderPx);
  auto draw = [cache, scene_w, scene_h, render = std::move(render),
               frame = std::move(frame)](cairo_t* cr) {
    if (!*cache) *cache = std::make_unique<View>(render(scene_w, scene_h));
    frame(cr, **cache);
  };
  return {std::move(id), std::move(title), std::move(description), width_px,
          height_px,     std::move(draw),  PlateKind::k3d};
}

}  // namespace optiline::render::gl
