#pragma once
/** The one decoded image of the renderer (GL read-back, PNG decode, SVG rasterisation) and its
 *  one conversion into a Cairo surface. */
#include <cstdint>
#include <string>
#include <vector>

#include "render/cairo/cairo_handles.hpp"

namespace optiline::render {

/** A decoded image: straight (un-premultiplied) RGBA8, rows top first. */
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes
};

/** Copies an image into a new Cairo ARGB32 surface (premultiplied alpha, native byte order,
 *  rounded to nearest). `what` names the caller in a Cairo error (core::OutputError). */
SurfacePtr premultiplied_surface(const Image& image, const std::string& what);

}  // namespace optiline::render
