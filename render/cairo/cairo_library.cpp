// Cairo (with pixman, fontconfig, FreeType, libpng and the X11/xcb libraries it is built with: 18
// shared libraries, 2.6 ms of every start-up's 8) is opened with dlopen the first time a plate is
// drawn or a PNG is read, not when optiline starts: scoring a flight, `optiline xc F -o F.json`
// or `--version` never map it (README "Start-up"). The executable does not link libcairo or
// libfreetype; this file defines each Cairo and FreeType entry point optiline calls as a
// forwarder to the library's own, as gl/osmesa_loader.cpp does for GL, so the plates call Cairo as
// usual. Each forwarder is declared by the library's own header, so a signature written wrongly
// here fails to compile; a Cairo function used elsewhere needs its line here (the link fails
// without). librsvg, opened later by image_diff.cpp, links libcairo.so.2 itself and finds the copy
// already loaded, so surfaces pass between the two.
#include <cairo-ft.h>
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <dlfcn.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include "core/shared_library.hpp"

namespace optiline::render {
namespace {

/** libcairo's handle, opened on the first call (thread-safe). Throws core::DeviceError. */
void* cairo_library() {
  static void* const handle =
      core::open_shared_library({OPTILINE_CAIRO_SONAME, "libcairo.so.2", "libcairo.so"}, RTLD_LOCAL,
                                "plates need Cairo: apt-get install libcairo2");
  return handle;
}

}  // namespace

/** `name` in libcairo, typed as the header declares it. FreeType's entry points come from the
 *  same handle: libcairo links libfreetype, and dlsym searches a handle's dependencies too.
 *  Throws core::DeviceError. */
template <typename Fn>
Fn* cairo_symbol(const char* name) {
  return reinterpret_cast<Fn*>(
      core::shared_library_symbol(cairo_library(), OPTILINE_CAIRO_SONAME, name));
}

}  // namespace optiline::render

// One forwarder: resolves the library's `name` on its first call, then calls it.
#define OPTILINE_CAIRO_FORWARD(ret, name, params, args)                            \
  ret name params {                                                                \
    static auto* const fn = optiline::render::cairo_symbol<decltype(name)>(#name); \
    return fn args;                                                                \
  }

extern "C" {

OPTILINE_CAIRO_FORWARD(FT_Error, FT_Init_FreeType, (FT_Library * alibrary), (alibrary))
OPTILINE_CAIRO_FORWARD(FT_Error, FT_New_Memory_Face,
                       (FT_Library library, const FT_Byte* file_base, FT_Long file_size,
                        FT_Long face_index, FT_Face* aface),
                       (library, file_base, file_size, face_index, aface))
OPTILINE_CAIRO_FORWARD(void, cairo_arc,
                       (cairo_t * cr, double xc, double yc, double radius, double angle1,
                        double angle2),
                       (cr, xc, yc, radius, angle1, angle2))
OPTILINE_CAIRO_FORWARD(void, cairo_clip, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_close_path, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(cairo_t*, cairo_create, (cairo_surface_t * target), (target))
OPTILINE_CAIRO_FORWARD(void, cairo_destroy, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_fill, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_fill_preserve, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_font_extents, (cairo_t * cr, cairo_font_extents_t* extents),
                       (cr, extents))
OPTILINE_CAIRO_FORWARD(cairo_font_type_t, cairo_font_face_get_type, (cairo_font_face_t * font_face),
                       (font_face))
OPTILINE_CAIRO_FORWARD(cairo_status_t, cairo_font_face_status, (cairo_font_face_t * font_face),
                       (font_face))
OPTILINE_CAIRO_FORWARD(cairo_font_options_t*, cairo_font_options_create, (void), ())
OPTILINE_CAIRO_FORWARD(void, cairo_font_options_destroy, (cairo_font_options_t * options),
                       (options))
OPTILINE_CAIRO_FORWARD(void, cairo_font_options_set_antialias,
                       (cairo_font_options_t * options, cairo_antialias_t antialias),
                       (options, antialias))
OPTILINE_CAIRO_FORWARD(void, cairo_font_options_set_hint_metrics,
                       (cairo_font_options_t * options, cairo_hint_metrics_t hint_metrics),
                       (options, hint_metrics))
OPTILINE_CAIRO_FORWARD(void, cairo_font_options_set_hint_style,
                       (cairo_font_options_t * options, cairo_hint_style_t hint_style),
                       (options, hint_style))
OPTILINE_CAIRO_FORWARD(void, cairo_font_options_set_subpixel_order,
                       (cairo_font_options_t * options, cairo_subpixel_order_t subpixel_order),
                       (options, subpixel_order))
OPTILINE_CAIRO_FORWARD(cairo_status_t, cairo_font_options_status, (cairo_font_options_t * options),
                       (options))
OPTILINE_CAIRO_FORWARD(cairo_font_face_t*, cairo_ft_font_face_create_for_ft_face,
                       (FT_Face face, int load_flags), (face, load_flags))
OPTILINE_CAIRO_FORWARD(void, cairo_ft_font_face_set_synthesize,
                       (cairo_font_face_t * font_face, unsigned int synth_flags),
                       (font_face, synth_flags))
OPTILINE_CAIRO_FORWARD(cairo_pattern_t*, cairo_get_source, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(cairo_surface_t*, cairo_image_surface_create,
                       (cairo_format_t format, int width, int height), (format, width, height))
OPTILINE_CAIRO_FORWARD(cairo_surface_t*, cairo_image_surface_create_from_png_stream,
                       (cairo_read_func_t read_func, void* closure), (read_func, closure))
OPTILINE_CAIRO_FORWARD(unsigned char*, cairo_image_surface_get_data, (cairo_surface_t * surface),
                       (surface))
OPTILINE_CAIRO_FORWARD(int, cairo_image_surface_get_height, (cairo_surface_t * surface), (surface))
OPTILINE_CAIRO_FORWARD(int, cairo_image_surface_get_stride, (cairo_surface_t * surface), (surface))
OPTILINE_CAIRO_FORWARD(int, cairo_image_surface_get_width, (cairo_surface_t * surface), (surface))
OPTILINE_CAIRO_FORWARD(void, cairo_line_to, (cairo_t * cr, double x, double y), (cr, x, y))
OPTILINE_CAIRO_FORWARD(void, cairo_move_to, (cairo_t * cr, double x, double y), (cr, x, y))
OPTILINE_CAIRO_FORWARD(void, cairo_new_path, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_new_sub_path, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_paint, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_pattern_add_color_stop_rgb,
                       (cairo_pattern_t * pattern, double offset, double red, double green,
                        double blue),
                       (pattern, offset, red, green, blue))
OPTILINE_CAIRO_FORWARD(cairo_pattern_t*, cairo_pattern_create_linear,
                       (double x0, double y0, double x1, double y1), (x0, y0, x1, y1))
OPTILINE_CAIRO_FORWARD(void, cairo_pattern_destroy, (cairo_pattern_t * pattern), (pattern))
OPTILINE_CAIRO_FORWARD(void, cairo_pattern_set_extend,
                       (cairo_pattern_t * pattern, cairo_extend_t extend), (pattern, extend))
OPTILINE_CAIRO_FORWARD(void, cairo_pattern_set_filter,
                       (cairo_pattern_t * pattern, cairo_filter_t filter), (pattern, filter))
OPTILINE_CAIRO_FORWARD(cairo_status_t, cairo_pattern_status, (cairo_pattern_t * pattern), (pattern))
OPTILINE_CAIRO_FORWARD(cairo_surface_t*, cairo_pdf_surface_create_for_stream,
                       (cairo_write_func_t write_func, void* closure, double width_in_points,
                        double height_in_points),
                       (write_func, closure, width_in_points, height_in_points))
OPTILINE_CAIRO_FORWARD(void, cairo_pdf_surface_set_metadata,
                       (cairo_surface_t * surface, cairo_pdf_metadata_t metadata, const char* utf8),
                       (surface, metadata, utf8))
OPTILINE_CAIRO_FORWARD(void, cairo_rectangle,
                       (cairo_t * cr, double x, double y, double width, double height),
                       (cr, x, y, width, height))
OPTILINE_CAIRO_FORWARD(void, cairo_restore, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_rotate, (cairo_t * cr, double angle), (cr, angle))
OPTILINE_CAIRO_FORWARD(void, cairo_save, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_scale, (cairo_t * cr, double sx, double sy), (cr, sx, sy))
OPTILINE_CAIRO_FORWARD(void, cairo_set_antialias, (cairo_t * cr, cairo_antialias_t antialias),
                       (cr, antialias))
OPTILINE_CAIRO_FORWARD(void, cairo_set_dash,
                       (cairo_t * cr, const double* dashes, int num_dashes, double offset),
                       (cr, dashes, num_dashes, offset))
OPTILINE_CAIRO_FORWARD(void, cairo_set_font_face, (cairo_t * cr, cairo_font_face_t* font_face),
                       (cr, font_face))
OPTILINE_CAIRO_FORWARD(void, cairo_set_font_options,
                       (cairo_t * cr, const cairo_font_options_t* options), (cr, options))
OPTILINE_CAIRO_FORWARD(void, cairo_set_font_size, (cairo_t * cr, double size), (cr, size))
OPTILINE_CAIRO_FORWARD(void, cairo_set_line_cap, (cairo_t * cr, cairo_line_cap_t line_cap),
                       (cr, line_cap))
OPTILINE_CAIRO_FORWARD(void, cairo_set_line_join, (cairo_t * cr, cairo_line_join_t line_join),
                       (cr, line_join))
OPTILINE_CAIRO_FORWARD(void, cairo_set_line_width, (cairo_t * cr, double width), (cr, width))
OPTILINE_CAIRO_FORWARD(void, cairo_set_operator, (cairo_t * cr, cairo_operator_t op), (cr, op))
OPTILINE_CAIRO_FORWARD(void, cairo_set_source, (cairo_t * cr, cairo_pattern_t* source),
                       (cr, source))
OPTILINE_CAIRO_FORWARD(void, cairo_set_source_rgb,
                       (cairo_t * cr, double red, double green, double blue),
                       (cr, red, green, blue))
OPTILINE_CAIRO_FORWARD(void, cairo_set_source_rgba,
                       (cairo_t * cr, double red, double green, double blue, double alpha),
                       (cr, red, green, blue, alpha))
OPTILINE_CAIRO_FORWARD(void, cairo_set_source_surface,
                       (cairo_t * cr, cairo_surface_t* surface, double x, double y),
                       (cr, surface, x, y))
OPTILINE_CAIRO_FORWARD(void, cairo_show_page, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_show_text, (cairo_t * cr, const char* utf8), (cr, utf8))
OPTILINE_CAIRO_FORWARD(cairo_status_t, cairo_status, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(const char*, cairo_status_to_string, (cairo_status_t status), (status))
OPTILINE_CAIRO_FORWARD(void, cairo_stroke, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_stroke_extents,
                       (cairo_t * cr, double* x1, double* y1, double* x2, double* y2),
                       (cr, x1, y1, x2, y2))
OPTILINE_CAIRO_FORWARD(void, cairo_stroke_preserve, (cairo_t * cr), (cr))
OPTILINE_CAIRO_FORWARD(void, cairo_surface_destroy, (cairo_surface_t * surface), (surface))
OPTILINE_CAIRO_FORWARD(void, cairo_surface_finish, (cairo_surface_t * surface), (surface))
OPTILINE_CAIRO_FORWARD(void, cairo_surface_flush, (cairo_surface_t * surface), (surface))
OPTILINE_CAIRO_FORWARD(void, cairo_surface_mark_dirty, (cairo_surface_t * surface), (surface))
OPTILINE_CAIRO_FORWARD(cairo_status_t, cairo_surface_status, (cairo_surface_t * surface), (surface))
OPTILINE_CAIRO_FORWARD(cairo_status_t, cairo_surface_write_to_png,
                       (cairo_surface_t * surface, const char* filename), (surface, filename))
OPTILINE_CAIRO_FORWARD(cairo_status_t, cairo_surface_write_to_png_stream,
                       (cairo_surface_t * surface, cairo_write_func_t write_func, void* closure),
                       (surface, write_func, closure))
OPTILINE_CAIRO_FORWARD(cairo_surface_t*, cairo_svg_surface_create_for_stream,
                       (cairo_write_func_t write_func, void* closure, double width_in_points,
                        double height_in_points),
                       (write_func, closure, width_in_points, height_in_points))
OPTILINE_CAIRO_FORWARD(void, cairo_svg_surface_restrict_to_version,
                       (cairo_surface_t * surface, cairo_svg_version_t version), (surface, version))
OPTILINE_CAIRO_FORWARD(void, cairo_svg_surface_set_document_unit,
                       (cairo_surface_t * surface, cairo_svg_unit_t unit), (surface, unit))
OPTILINE_CAIRO_FORWARD(void, cairo_text_extents,
                       (cairo_t * cr, const char* utf8, cairo_text_extents_t* extents),
                       (cr, utf8, extents))
OPTILINE_CAIRO_FORWARD(void, cairo_translate, (cairo_t * cr, double tx, double ty), (cr, tx, ty))
OPTILINE_CAIRO_FORWARD(void, cairo_user_to_device, (cairo_t * cr, double* x, double* y), (cr, x, y))

}  // extern "C"
