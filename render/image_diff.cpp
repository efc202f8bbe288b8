#include "render/image_diff.hpp"

#include <cairo.h>
#include <dlfcn.h>
#include <librsvg/rsvg.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/shared_library.hpp"
#include "render/cairo/cairo_handles.hpp"

namespace optiline::render {
namespace {

struct ReadState {
  const std::string* bytes;
  std::size_t pos;
};

cairo_status_t read_chunk(void* closure, unsigned char* data, unsigned int length) {
  auto* st = static_cast<ReadState*>(closure);
  if (st->pos + length > st->bytes->size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, st->bytes->data() + st->pos, length);
  st->pos += length;
  return CAIRO_STATUS_SUCCESS;
}

cairo_status_t append_chunk(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

/** The surface as straight RGBA (every Cairo format normalised to ARGB32, un-premultiplied). */
Image image_of(cairo_surface_t* s, const std::string& name) {
  // Normalise every PNG flavour (RGB24, A8, ...) to ARGB32, then un-premultiply.
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  auto argb = own_surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h), "decode " + name);
  {
    auto cr = own_context(cairo_create(argb.get()), "decode " + name);
    cairo_set_operator(cr.get(), CAIRO_OPERATOR_SOURCE);
    cairo_set_source_surface(cr.get(), s, 0, 0);
    cairo_paint(cr.get());
    check_context(cr.get(), "decode " + name);
  }
  cairo_surface_flush(argb.get());
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  const unsigned char* data = cairo_image_surface_get_data(argb.get());
  const int stride = cairo_image_surface_get_stride(argb.get());
  for (int y = 0; y < h; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x) {
      const std::uint32_t p = row[x];
      const unsigned a = p >> 24, r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
      std::uint8_t* o = &img.rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      if (a == 0) {
        o[0] = o[1] = o[2] = o[3] = 0;
      } else {
        o[0] = static_cast<std::uint8_t>(std::min(255u, (r * 255 + a / 2) / a));
        o[1] = static_cast<std::uint8_t>(std::min(255u, (g * 255 + a / 2) / a));
        o[2] = static_cast<std::uint8_t>(std::min(255u, (b * 255 + a / 2) / a));
        o[3] = static_cast<std::uint8_t>(a);
      }
    }
  }
  return img;
}

}  // namespace

Image decode_png(const std::string& png_bytes, const std::string& name) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png_bytes.size() < 8 || std::memcmp(png_bytes.data(), kSignature, 8) != 0) {
    throw core::InputError(name, "not a PNG file (bad signature)");
  }
  ReadState st{&png_bytes, 0};
  SurfacePtr s(cairo_image_surface_create_from_png_stream(read_chunk, &st));
  if (!s || cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) {
    throw core::InputError(name, std::string("cannot decode PNG: ") +
                                     cairo_status_to_string(s ? cairo_surface_status(s.get())
                                                              : CAIRO_STATUS_NO_MEMORY));
  }
  return image_of(s.get(), name);
}

Image read_png(const std::string& path) {
  return decode_png(core::read_file(path, 256u << 20), path);
}

std::string encode_png(const Image& image) {
  auto s = premultiplied_surface(image, "encode PNG");
  std::string out;
  check_cairo(cairo_surface_write_to_png_stream(s.get(), append_chunk, &out), "encode PNG");
  return out;
}

namespace {

/** librsvg, with GLib, GIO, Pango, libxml2 and ICU (26 shared libraries, twice the start-up's
 *  relocations), is opened with dlopen the first time an SVG is rasterised, as libOSMesa is
 *  (gl/osmesa_loader.cpp): only `optiline diff` on SVG plates needs it, so scoring a flight or
 *  `--version` never loads it. Its headers give the types; the entry points come from dlsym
 *  (GLib's from librsvg's dependency tree). */
struct Rsvg {
  decltype(&rsvg_handle_new_from_data) new_from_data = nullptr;
  decltype(&rsvg_handle_get_intrinsic_size_in_pixels) intrinsic_size = nullptr;
  decltype(&rsvg_handle_render_document) render_document = nullptr;
  decltype(&g_error_free) error_free = nullptr;
  decltype(&g_object_unref) object_unref = nullptr;
};

Rsvg load_rsvg() {
  void* h =
      core::open_shared_library({OPTILINE_RSVG_SONAME, "librsvg-2.so.2", "librsvg-2.so"},
                                RTLD_LOCAL, "SVG plates need librsvg: apt-get install librsvg2-2");
  auto sym = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(
        core::shared_library_symbol(h, OPTILINE_RSVG_SONAME, name));
  };
  Rsvg lib;
  sym(lib.new_from_data, "rsvg_handle_new_from_data");
  sym(lib.intrinsic_size, "rsvg_handle_get_intrinsic_size_in_pixels");
  sym(lib.render_document, "rsvg_handle_render_document");
  sym(lib.error_free, "g_error_free");
  sym(lib.object_unref, "g_object_unref");
  return lib;
}

/** The library's entry points, resolved once (thread-safe; a failed load throws out of the
 *  initialiser, so the next call tries again). Throws core::DeviceError. */
const Rsvg& rsvg() {
  static const Rsvg lib = load_rsvg();
  return lib;
}

}  // namespace

Image rasterise_svg(const std::string& svg_bytes, const std::string& name, int width, int height) {
  const Rsvg& lib = rsvg();
  GError* err = nullptr;
  RsvgHandle* handle =
      lib.new_from_data(reinterpret_cast<const guint8*>(svg_bytes.data()), svg_bytes.size(), &err);
  if (!handle) {
    const std::string why = err ? err->message : "unknown error";
    if (err) lib.error_free(err);
    throw core::InputError(name, "cannot read SVG: " + why);
  }
  std::unique_ptr<RsvgHandle, void (*)(gpointer)> own(handle, lib.object_unref);
  gdouble w = 0, h = 0;
  if (width <= 0 || height <= 0) {
    if (!lib.intrinsic_size(handle, &w, &h) || !(w >= 1) || !(h >= 1)) {
      throw core::InputError(name, "SVG has no size in pixels (width/height)");
    }
    width = static_cast<int>(std::lround(w));
    height = static_cast<int>(std::lround(h));
  }
  if (width > 20000 || height > 20000) throw core::InputError(name, "SVG larger than 20000 px");
  auto surface = own_surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height),
                             "rasterising " + name);
  {
    auto cr = own_context(cairo_create(surface.get()), "rasterising " + name);
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    const RsvgRectangle viewport{0, 0, static_cast<double>(width), static_cast<double>(height)};
    if (!lib.render_document(handle, cr.get(), &viewport, &err)) {
      const std::string why = err ? err->message : "unknown error";
      if (err) lib.error_free(err);
      throw core::InputError(name, "cannot render SVG: " + why);
    }
    check_context(cr.get(), "rasterising " + name);
  }
  cairo_surface_flush(surface.get());
  return image_of(surface.get(), name);
}

double ssim(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size()) return 0;
  auto luma = [](const Image& im, int x, int y) {
    const std::uint8_t* p = &im.rgba[(static_cast<std::size_t>(y) * im.width + x) * 4];
    // Composited on white, so transparent and white pixels agree.
    const double al = p[3] / 255.0;
    const double r = p[0] * al + 255 * (1 - al), g = p[1] * al + 255 * (1 - al),
                 bl = p[2] * al + 255 * (1 - al);
    return 0.299 * r + 0.587 * g + 0.114 * bl;
  };
  constexpr int kWin = 8, kStep = 4;
  constexpr double kC1 = (0.01 * 255) * (0.01 * 255), kC2 = (0.03 * 255) * (0.03 * 255);
  double sum = 0;
  long long windows = 0;
  for (int y0 = 0; y0 + kWin <= a.height; y0 += kStep) {
    for (int x0 = 0; x0 + kWin <= a.width; x0 += kStep) {
      double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
      for (int y = y0; y < y0 + kWin; ++y) {
        for (int x = x0; x < x0 + kWin; ++x) {
          const double la = luma(a, x, y), lb = luma(b, x, y);
          ma += la, mb += lb, va += la * la, vb += lb * lb, cov += la * lb;
        }
      }
      constexpr double n = kWin * kWin;
      ma /= n, mb /= n;
      va = va / n - ma * ma, vb = vb / n - mb * mb, cov = cov / n - ma * mb;
      sum +=
          ((2 * ma * mb + kC1) * (2 * cov + kC2)) / ((ma * ma + mb * mb + kC1) * (va + vb + kC2));
      ++windows;
    }
  }
  if (windows == 0) return a.rgba == b.rgba ? 1.0 : 0.0;
  return sum / static_cast<double>(windows);
}

DiffResult compare_images(const Image& actual, const Image& expected, const DiffTolerance& tol) {
  DiffResult r;
  r.width = actual.width;
  r.height = actual.height;
  r.expected_width = expected.width;
  r.expected_height = expected.height;
  r.same_size = actual.width == expected.width && actual.height == expected.height &&
                actual.rgba.size() == expected.rgba.size();
  r.diff.width = actual.width;
  r.diff.height = actual.height;
  r.diff.rgba.assign(actual.rgba.size(), 255);
  if (!r.same_size) {
    r.pixels = static_cast<std::int64_t>(actual.width) * actual.height;
    r.differing = r.pixels;
    r.fraction = 1;
    r.max_channel_delta = 255;
    r.pass = false;
    return r;
  }
  r.pixels = static_cast<std::int64_t>(actual.width) * actual.height;
  for (std::int64_t i = 0; i < r.pixels; ++i) {
    const std::uint8_t* a = &actual.rgba[static_cast<std::size_t>(i) * 4];
    const std::uint8_t* e = &expected.rgba[static_cast<std::size_t>(i) * 4];
    int delta = 0;
    for (int c = 0; c < 4; ++c) delta = std::max(delta, std::abs(int(a[c]) - int(e[c])));
    r.max_channel_delta = std::max(r.max_channel_delta, delta);
    std::uint8_t* d = &r.diff.rgba[static_cast<std::size_t>(i) * 4];
    if (delta > tol.channel_tol) {
      ++r.differing;
      d[0] = 230, d[1] = 20, d[2] = 30, d[3] = 255;
    } else {
      // Faded actual image, so the red marks can be located.
      const int lum = (299 * a[0] + 587 * a[1] + 114 * a[2]) / 1000;
      const auto faded = static_cast<std::uint8_t>(255 - (255 - lum) / 4);
      d[0] = d[1] = d[2] = faded;
      d[3] = 255;
    }
  }
  r.fraction = r.pixels ? static_cast<double>(r.differing) / static_cast<double>(r.pixels) : 0;
  r.pass = !tol.pixels_checked() || r.fraction <= tol.max_fraction;
  if (tol.min_ssim > 0) {
    r.ssim = ssim(actual, expected);
    r.pass = r.pass && r.ssim >= tol.min_ssim;
  }
  return r;
}

std::string describe(const DiffResult& r, const DiffTolerance& tol) {
  char buf[256];
  if (!r.same_size) {
    std::snprintf(buf, sizeof buf, "images differ in size: actual %dx%d, reference %dx%d", r.width,
                  r.height, r.expected_width, r.expected_height);
    return buf;
  }
  char allowed[64];
  if (tol.pixels_checked()) {
    std::snprintf(allowed, sizeof allowed, "allowed %.4f%%", 100 * tol.max_fraction);
  } else {
    std::snprintf(allowed, sizeof allowed, "not checked");
  }
  std::snprintf(buf, sizeof buf,
                "size %dx%d, differing %lld of %lld pixels (%.4f%%, %s) beyond channel tolerance "
                "%d, max channel delta %d",
                r.width, r.height, static_cast<long long>(r.differing),
                static_cast<long long>(r.pixels), 100 * r.fraction, allowed, tol.channel_tol,
                r.max_channel_delta);
  std::string out = buf;
  if (r.ssim >= 0) {
    std::snprintf(buf, sizeof buf, ", SSIM %.5f (at least %.5f)", r.ssim, tol.min_ssim);
    out += buf;
  }
  return out;
}

}  // namespace optiline::render
