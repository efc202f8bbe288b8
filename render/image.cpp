#include "render/image.hpp"

#include <cairo.h>

#include <cstddef>

namespace optiline::render {

SurfacePtr premultiplied_surface(const Image& image, const std::string& what) {
  auto surface =
      own_surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height), what);
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4];
      const unsigned a = p[3];
      const unsigned r = (p[0] * a + 127) / 255, g = (p[1] * a + 127) / 255,
                     b = (p[2] * a + 127) / 255;
      row[x] = (a << 24) | (r << 16) | (g << 8) | b;
    }
  }
  cairo_surface_mark_dirty(surface.get());
  return surface;
}

}  // namespace optiline::render
