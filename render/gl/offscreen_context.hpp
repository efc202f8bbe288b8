#pragma once
/** Off-screen OpenGL: the ONE interface behind which GL context creation lives. Today it is
 *  OSMesa (software, deterministic on Mesa 22.3 llvmpipe); OSMesa is removed in Mesa 25.1, so an
 *  EGL pbuffer/surfaceless backend can replace create_offscreen_context() without touching any
 *  scene code. */
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace optiline::render::gl {

/** A current GL context with a colour + 24-bit depth framebuffer of a fixed size. */
class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  /** Framebuffer width, px. */
  virtual int width() const = 0;
  /** Framebuffer height, px. */
  virtual int height() const = 0;
  /** Waits for GL and returns the framebuffer, top row first. Throws core::DeviceError. */
  virtual Image read_pixels() = 0;
  /** GL_RENDERER of the context, for diagnostics. */
  virtual std::string renderer() const = 0;
};

/** Creates a context of width x height px and makes it current on this thread. Throws
 *  core::DeviceError naming the call that failed. */
std::unique_ptr<OffscreenContext> create_offscreen_context(int width, int height);

/** Box-filters an image down by an integer factor (supersampling: OSMesa has no MSAA). */
Image downsample(const Image& image, int factor);

}  // namespace optiline::render::gl
