#pragma once
/** RAII holders for Cairo objects (in the manner of Mapnik's include/mapnik/cairo/): every
 *  object is owned by a unique_ptr with its destroy function, and every status is checked, so a
 *  failed allocation or a bad drawing call becomes core::OutputError with Cairo's status text
 *  instead of a silently blank plate. */
#include <cairo.h>

#include <memory>
#include <string>

namespace optiline::render {

/** Deleter for cairo_surface_t. */
struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const noexcept { cairo_surface_destroy(s); }
};
/** Deleter for cairo_t. */
struct ContextDeleter {
  void operator()(cairo_t* c) const noexcept { cairo_destroy(c); }
};
/** Deleter for cairo_pattern_t. */
struct PatternDeleter {
  void operator()(cairo_pattern_t* p) const noexcept { cairo_pattern_destroy(p); }
};
/** Deleter for cairo_font_options_t. */
struct FontOptionsDeleter {
  void operator()(cairo_font_options_t* o) const noexcept { cairo_font_options_destroy(o); }
};

/** An owned Cairo surface. */
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
/** An owned Cairo drawing context. */
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;
/** An owned Cairo pattern. */
using PatternPtr = std::unique_ptr<cairo_pattern_t, PatternDeleter>;
/** Owned Cairo font options. */
using FontOptionsPtr = std::unique_ptr<cairo_font_options_t, FontOptionsDeleter>;

/** Throws core::OutputError("<what>: <cairo status text>") unless `status` is success. */
void check_cairo(cairo_status_t status, const std::string& what);

/** Takes ownership of a new surface and checks its status (what: the call that made it). */
SurfacePtr own_surface(cairo_surface_t* surface, const std::string& what);

/** Takes ownership of a new context and checks its status. */
ContextPtr own_context(cairo_t* context, const std::string& what);

/** Takes ownership of a new pattern and checks its status. */
PatternPtr own_pattern(cairo_pattern_t* pattern, const std::string& what);

/** Checks the context's sticky error status after drawing (what: which plate). */
void check_context(cairo_t* cr, const std::string& what);

}  // namespace optiline::render
