// OSMesa implementation of the off-screen context (see offscreen_context.hpp).
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstring>

#include "core/errors.hpp"
#include "render/gl/offscreen_context.hpp"

namespace optiline::render::gl {
namespace {

class OsMesaContext final : public OffscreenContext {
 public:
  OsMesaContext(int w, int h) : width_(w), height_(h) {
    if (w <= 0 || h <= 0 || w > 8192 || h > 8192) {
      throw core::DeviceError("OSMesa context size " + std::to_string(w) + "x" + std::to_string(h) +
                              " out of range");
    }
    buffer_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0);
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!ctx_) throw core::DeviceError("OSMesaCreateContextExt(OSMESA_RGBA, depth 24) failed");
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w, h)) {
      OSMesaDestroyContext(ctx_);
      throw core::DeviceError("OSMesaMakeCurrent(" + std::to_string(w) + "x" + std::to_string(h) +
                              ") failed");
    }
    // Rows top first, like Cairo image surfaces.
    OSMesaPixelStore(OSMESA_Y_UP, 0);
  }
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  int width() const override { return width_; }
  int height() const override { return height_; }

  Image read_pixels() override {
    glFinish();
    const GLenum err = glGetError();
    if (err != GL_NO_ERROR) {
      throw core::DeviceError("OpenGL error 0x" + hex(err) + " while rendering (OSMesa)");
    }
    Image img;
    img.width = width_;
    img.height = height_;
    img.rgba = buffer_;
    return img;
  }

  std::string renderer() const override {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "unknown";
  }

 private:
  static std::string hex(unsigned v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04x", v);
    return buf;
  }
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
  OSMesaContext ctx_ = nullptr;
};

}  // namespace

std::unique_ptr<OffscreenContext> create_offscreen_context(int width, int height) {
  return std::make_unique<OsMesaContext>(width, height);
}

Image downsample(const Image& image, int factor) {
  if (factor <= 1) return image;
  Image out;
  out.width = image.width / factor;
  out.height = image.height / factor;
  out.rgba.assign(static_cast<std::size_t>(out.width) * out.height * 4, 0);
  const int n = factor * factor;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < factor; ++dy) {
          const std::size_t row = static_cast<std::size_t>(y * factor + dy) * image.width;
          for (int dx = 0; dx < factor; ++dx) {
            sum += image.rgba[(row + static_cast<std::size_t>(x * factor + dx)) * 4 + c];
          }
        }
        out.rgba[(static_cast<std::size_t>(y) * out.width + x) * 4 + c] =
            static_cast<std::uint8_t>((sum + n / 2) / n);
      }
    }
  }
  return out;
}

}  // namespace optiline::render::gl

// Mesa 22.3's OSMesa keeps a few framebuffer objects after OSMesaDestroyContext (they are
// freed only when the library unloads). LeakSanitizer would fail every sanitizer run that
// renders a 3-D plate, so leaks allocated inside libOSMesa, and only those, are suppressed.
// The runtime calls this hook when it exists; in other builds it is never called.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
