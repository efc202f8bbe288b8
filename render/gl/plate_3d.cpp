#include "render/gl/plate_3d.hpp"

#include <GL/gl.h>

#include "render/cairo/cairo_handles.hpp"
#include "render/image.hpp"

namespace optiline::render::gl {

std::unique_ptr<OffscreenContext> begin_scene(const Camera& camera) {
  const int w = camera.width * kSupersample, h = camera.height * kSupersample;
  auto context = create_offscreen_context(w, h);
  glViewport(0, 0, w, h);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  camera.load();
  return context;
}

Image finish_scene(OffscreenContext& context) {
  return downsample(context.read_pixels(), kSupersample);
}

Frame paint_scene(cairo_t* cr, const Image& scene, int width_px, int height_px) {
  SurfacePtr image = premultiplied_surface(scene, "a 3-D view");
  cairo_set_source_surface(cr, image.get(), 0, kHeaderPx);
  cairo_paint(cr);
  return {0, kHeaderPx, width_px - static_cast<double>(kSidePanelPx), height_px - kHeaderPx};
}

}  // namespace optiline::render::gl
