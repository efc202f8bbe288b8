#include "render/plate.hpp"

#include <cairo-svg.h>

#include "core/errors.hpp"
#include "render/cairo/cairo_handles.hpp"

namespace optiline::render {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check_plate(const Plate& plate) {
  if (plate.width_px <= 0 || plate.height_px <= 0 || !plate.draw) {
    throw core::OutputError("plate " + plate.id + ": no canvas size or draw function");
  }
}

}  // namespace

cairo_surface_t* render_image(const Plate& plate) {
  check_plate(plate);
  auto surface =
      own_surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, plate.width_px, plate.height_px),
                  "cairo_image_surface_create for plate " + plate.id);
  {
    auto cr = own_context(cairo_create(surface.get()), "cairo_create for plate " + plate.id);
    plate.draw(cr.get());
    check_context(cr.get(), "drawing plate " + plate.id);
  }
  cairo_surface_flush(surface.get());
  check_cairo(cairo_surface_status(surface.get()), "plate " + plate.id);
  return surface.release();
}

std::string render_png(const Plate& plate) {
  SurfacePtr surface(render_image(plate));
  std::string out;
  check_cairo(cairo_surface_write_to_png_stream(surface.get(), append_to_string, &out),
              "writing PNG of plate " + plate.id);
  return out;
}

std::string render_svg(const Plate& plate) {
  check_plate(plate);
  std::string out;
  {
    auto surface = own_surface(cairo_svg_surface_create_for_stream(append_to_string, &out,
                                                                   plate.width_px, plate.height_px),
                               "cairo_svg_surface_create for plate " + plate.id);
    cairo_svg_surface_restrict_to_version(surface.get(), CAIRO_SVG_VERSION_1_1);
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
    {
      auto cr =
          own_context(cairo_create(surface.get()), "cairo_create (SVG) for plate " + plate.id);
      plate.draw(cr.get());
      check_context(cr.get(), "drawing plate " + plate.id + " (SVG)");
    }
    cairo_surface_finish(surface.get());
    check_cairo(cairo_surface_status(surface.get()), "finishing SVG of plate " + plate.id);
  }
  return out;
}

}  // namespace optiline::render
