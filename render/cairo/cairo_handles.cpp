#include "render/cairo/cairo_handles.hpp"

#include "core/errors.hpp"

namespace optiline::render {

void check_cairo(cairo_status_t status, const std::string& what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw core::OutputError(what + ": " + cairo_status_to_string(status));
  }
}

SurfacePtr own_surface(cairo_surface_t* surface, const std::string& what) {
  SurfacePtr p(surface);
  if (!p) throw core::OutputError(what + ": no surface");
  check_cairo(cairo_surface_status(p.get()), what);
  return p;
}

ContextPtr own_context(cairo_t* context, const std::string& what) {
  ContextPtr p(context);
  if (!p) throw core::OutputError(what + ": no context");
  check_cairo(cairo_status(p.get()), what);
  return p;
}

PatternPtr own_pattern(cairo_pattern_t* pattern, const std::string& what) {
  PatternPtr p(pattern);
  if (!p) throw core::OutputError(what + ": no pattern");
  check_cairo(cairo_pattern_status(p.get()), what);
  return p;
}

void check_context(cairo_t* cr, const std::string& what) { check_cairo(cairo_status(cr), what); }

}  // namespace optiline::render
