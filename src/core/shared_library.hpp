#pragma once
/** Shared libraries that optiline opens with dlopen when first used instead of linking them, so
 *  that start-up maps only what every command needs (README "Start-up"): Cairo and FreeType
 *  (render/cairo/cairo_library.cpp), libOSMesa (render/gl/osmesa_loader.cpp) and libgdal
 *  (src/terrain/gdal_library.cpp). */
#include <initializer_list>
#include <string>

namespace optiline::core {

/** The handle of the first of `sonames` that dlopen (RTLD_NOW | `flags`) loads; a library already
 *  loaded is found, not loaded twice. Throws core::DeviceError naming the first soname, the
 *  loader's reason and `hint` (what to install). */
void* open_shared_library(std::initializer_list<const char*> sonames, int flags,
                          const std::string& hint);

/** `name` in `handle` (opened as `library`). Throws core::DeviceError when it is missing. */
void* shared_library_symbol(void* handle, const char* library, const char* name);

}  // namespace optiline::core
