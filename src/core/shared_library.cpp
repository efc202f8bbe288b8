#include "core/shared_library.hpp"

#include <dlfcn.h>

#include "core/errors.hpp"

namespace optiline::core {

void* open_shared_library(std::initializer_list<const char*> sonames, int flags,
                          const std::string& hint) {
  std::string error;
  for (const char* name : sonames) {
    if (void* handle = ::dlopen(name, RTLD_NOW | flags)) return handle;
    if (error.empty()) error = ::dlerror();
  }
  std::string what = std::string("dlopen(") + *sonames.begin() + ") failed: " + error;
  if (!hint.empty()) what += " (" + hint + ")";
  throw DeviceError(what);
}

void* shared_library_symbol(void* handle, const char* library, const char* name) {
  void* sym = ::dlsym(handle, name);
  if (!sym) throw DeviceError(std::string("dlsym(") + library + ", " + name + ") failed");
  return sym;
}

}  // namespace optiline::core
