#pragma once
/** The one bundled font (DejaVu Sans, render/fonts/), loaded from the executable with FreeType:
 *  no fontconfig lookup, so the same glyphs are drawn on every machine. */
#include <cairo.h>

namespace optiline::render {

/** Regular or synthesised-bold weight of the bundled face. */
enum class FontWeight { kRegular, kBold };

/** The bundled face as a Cairo font face (created once; owned by the process). */
cairo_font_face_t* bundled_font_face(FontWeight weight);

/** Selects the bundled face at `size_px` with fixed options (gray antialias, no hinting, hint
 *  metrics off) so glyph placement never depends on the surface or the machine. */
void use_font(cairo_t* cr, double size_px, FontWeight weight = FontWeight::kRegular);

}  // namespace optiline::render
