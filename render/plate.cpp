#include "render/plate.hpp"

#include <cairo-svg.h>

#include <map>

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

std::string renumber_svg_ids(const std::string& svg) {
  // Cairo names <g id="surfaceN"> and <image id="imageN"> after process-wide surface counters,
  // so the same plate gets other numbers when other plates render first (or on another
  // thread). Renumbering each kind in order of first appearance makes the text a function of
  // the drawing alone. Only id="..." values and "#..." references are touched.
  static constexpr const char* kKinds[] = {"surface", "image"};
  std::map<std::string, std::map<std::string, int>> numbers;
  std::string out;
  out.reserve(svg.size());
  std::size_t i = 0;
  while (i < svg.size()) {
    const bool in_id = svg.compare(i, 4, "id=\"") == 0;
    const bool in_ref = svg[i] == '#';
    if (!in_id && !in_ref) {
      out += svg[i++];
      continue;
    }
    const std::size_t lead = in_id ? 4 : 1;
    out.append(svg, i, lead);
    i += lead;
    for (const char* kind : kKinds) {
      const std::size_t n = std::char_traits<char>::length(kind);
      if (svg.compare(i, n, kind) != 0) continue;
      std::size_t j = i + n;
      while (j < svg.size() && svg[j] >= '0' && svg[j] <= '9') ++j;
      if (j == i + n) break;
      auto& map = numbers[kind];
      const auto [it, fresh] =
          map.emplace(svg.substr(i + n, j - i - n), static_cast<int>(map.size()) + 1);
      (void)fresh;
      out += kind;
      out += std::to_string(it->second);
      i = j;
      break;
    }
  }
  return out;
}

SurfacePtr render_image(const Plate& plate) {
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
  return surface;
}

std::string render_png(const Plate& plate) {
  const SurfacePtr surface = render_image(plate);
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
  return renumber_svg_ids(out);
}

}  // namespace optiline::render
