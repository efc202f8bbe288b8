#include "render/cairo/font.hpp"

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <mutex>
#include <string>

#include "core/embedded.hpp"
#include "core/errors.hpp"
#include "render/cairo/cairo_handles.hpp"

OPTILINE_DECLARE_EMBEDDED(fonts)

namespace optiline::render {
namespace {

constexpr const char* kFontFile = "DejaVuSans.ttf";

/** Process-wide FreeType state: the library and the faces Cairo wraps. They are never freed,
 *  because Cairo caches scaled fonts that refer to the FT_Face until process exit. */
struct FontState {
  FT_Library library = nullptr;
  cairo_font_face_t* faces[2] = {nullptr, nullptr};
};

cairo_font_face_t* make_face(FT_Library library, std::string_view data, bool bold) {
  FT_Face face = nullptr;
  FT_Error err = FT_New_Memory_Face(library, reinterpret_cast<const FT_Byte*>(data.data()),
                                    static_cast<FT_Long>(data.size()), 0, &face);
  if (err != 0)
    throw core::OutputError(std::string("FT_New_Memory_Face(") + kFontFile +
                            ") failed with FreeType error " + std::to_string(err));
  cairo_font_face_t* cf = cairo_ft_font_face_create_for_ft_face(face, 0);
  check_cairo(cairo_font_face_status(cf), "cairo_ft_font_face_create_for_ft_face");
  if (bold) cairo_ft_font_face_set_synthesize(cf, CAIRO_FT_SYNTHESIZE_BOLD);
  return cf;
}

const FontState& state() {
  static FontState s;
  static std::once_flag once;
  std::call_once(once, [] {
    auto file = core::find_embedded(embedded::fonts(), kFontFile);
    if (!file)
      throw core::OutputError(std::string("bundled font ") + kFontFile + " is not embedded");
    if (FT_Init_FreeType(&s.library) != 0) throw core::OutputError("FT_Init_FreeType failed");
    s.faces[0] = make_face(s.library, file->data, false);
    s.faces[1] = make_face(s.library, file->data, true);
  });
  return s;
}

}  // namespace

cairo_font_face_t* bundled_font_face(FontWeight weight) {
  return state().faces[weight == FontWeight::kBold ? 1 : 0];
}

void use_font(cairo_t* cr, double size_px, FontWeight weight) {
  cairo_set_font_face(cr, bundled_font_face(weight));
  cairo_set_font_size(cr, size_px);
  FontOptionsPtr options(cairo_font_options_create());
  check_cairo(cairo_font_options_status(options.get()), "cairo_font_options_create");
  cairo_font_options_set_antialias(options.get(), CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options.get(), CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options.get(), CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_subpixel_order(options.get(), CAIRO_SUBPIXEL_ORDER_DEFAULT);
  cairo_set_font_options(cr, options.get());
}

}  // namespace optiline::render
