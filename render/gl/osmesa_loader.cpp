// libOSMesa (and with it libLLVM, ~100 MB of code to map and relocate) is opened with dlopen the
// first time a 3-D plate is drawn, not when optiline starts: scoring a flight, solving a course
// or `--version` never load it (start-up 50 -> a few ms, README "Start-up"). The executable does
// not link libOSMesa; instead this file defines each GL and OSMesa entry point optiline calls as
// a forwarder to the library's own, so the scene code and osmesa_context.cpp call GL as usual.
// A GL function used elsewhere in render/gl needs its forwarder here (the link fails without).
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include "core/shared_library.hpp"

namespace optiline::render::gl {
namespace {

/** The library handle, opened on the first call (thread-safe). Throws core::DeviceError. */
void* osmesa_library() {
  static void* const handle = core::open_shared_library(
      {OPTILINE_OSMESA_SONAME, "libOSMesa.so.8", "libOSMesa.so"}, RTLD_LOCAL, "");
  return handle;
}

/** The library's `name`, typed as our declaration of it. Throws core::DeviceError. */
template <typename Fn>
Fn* resolve(const char* name) {
  return reinterpret_cast<Fn*>(
      core::shared_library_symbol(osmesa_library(), OPTILINE_OSMESA_SONAME, name));
}

}  // namespace
}  // namespace optiline::render::gl

using optiline::render::gl::resolve;

extern "C" {

OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depth_bits, GLint stencil_bits,
                                                GLint accum_bits, OSMesaContext sharelist) {
  static auto* const fn = resolve<decltype(OSMesaCreateContextExt)>("OSMesaCreateContextExt");
  return fn(format, depth_bits, stencil_bits, accum_bits, sharelist);
}
GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                       GLsizei height) {
  static auto* const fn = resolve<decltype(OSMesaMakeCurrent)>("OSMesaMakeCurrent");
  return fn(ctx, buffer, type, width, height);
}
void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  static auto* const fn = resolve<decltype(OSMesaPixelStore)>("OSMesaPixelStore");
  fn(pname, value);
}
void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
  static auto* const fn = resolve<decltype(OSMesaDestroyContext)>("OSMesaDestroyContext");
  fn(ctx);
}

void GLAPIENTRY glBegin(GLenum mode) {
  static auto* const fn = resolve<decltype(glBegin)>("glBegin");
  fn(mode);
}
void GLAPIENTRY glEnd() {
  static auto* const fn = resolve<decltype(glEnd)>("glEnd");
  fn();
}
void GLAPIENTRY glVertex3d(GLdouble x, GLdouble y, GLdouble z) {
  static auto* const fn = resolve<decltype(glVertex3d)>("glVertex3d");
  fn(x, y, z);
}
void GLAPIENTRY glColor4d(GLdouble r, GLdouble g, GLdouble b, GLdouble a) {
  static auto* const fn = resolve<decltype(glColor4d)>("glColor4d");
  fn(r, g, b, a);
}
void GLAPIENTRY glLineWidth(GLfloat width) {
  static auto* const fn = resolve<decltype(glLineWidth)>("glLineWidth");
  fn(width);
}
void GLAPIENTRY glEnable(GLenum cap) {
  static auto* const fn = resolve<decltype(glEnable)>("glEnable");
  fn(cap);
}
void GLAPIENTRY glDisable(GLenum cap) {
  static auto* const fn = resolve<decltype(glDisable)>("glDisable");
  fn(cap);
}
void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  static auto* const fn = resolve<decltype(glViewport)>("glViewport");
  fn(x, y, width, height);
}
void GLAPIENTRY glShadeModel(GLenum mode) {
  static auto* const fn = resolve<decltype(glShadeModel)>("glShadeModel");
  fn(mode);
}
void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  static auto* const fn = resolve<decltype(glPolygonOffset)>("glPolygonOffset");
  fn(factor, units);
}
void GLAPIENTRY glMatrixMode(GLenum mode) {
  static auto* const fn = resolve<decltype(glMatrixMode)>("glMatrixMode");
  fn(mode);
}
void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
  static auto* const fn = resolve<decltype(glLoadMatrixd)>("glLoadMatrixd");
  fn(m);
}
void GLAPIENTRY glDepthMask(GLboolean flag) {
  static auto* const fn = resolve<decltype(glDepthMask)>("glDepthMask");
  fn(flag);
}
void GLAPIENTRY glDepthFunc(GLenum func) {
  static auto* const fn = resolve<decltype(glDepthFunc)>("glDepthFunc");
  fn(func);
}
void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  static auto* const fn = resolve<decltype(glClearColor)>("glClearColor");
  fn(r, g, b, a);
}
void GLAPIENTRY glClear(GLbitfield mask) {
  static auto* const fn = resolve<decltype(glClear)>("glClear");
  fn(mask);
}
void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
  static auto* const fn = resolve<decltype(glBlendFunc)>("glBlendFunc");
  fn(sfactor, dfactor);
}
void GLAPIENTRY glFinish() {
  static auto* const fn = resolve<decltype(glFinish)>("glFinish");
  fn();
}
GLenum GLAPIENTRY glGetError() {
  static auto* const fn = resolve<decltype(glGetError)>("glGetError");
  return fn();
}
const GLubyte* GLAPIENTRY glGetString(GLenum name) {
  static auto* const fn = resolve<decltype(glGetString)>("glGetString");
  return fn(name);
}

}  // extern "C"
