#include "osmesa_api.hpp"

#include <dlfcn.h>

#include "mapsim/common/error.hpp"

namespace mapsim::osmesa {

namespace {

constexpr const char* kLibrary = "libOSMesa.so.8";  // Debian's libosmesa6

Api load() {
  // Never closed: Mesa's threads and atexit handlers outlive any one renderer.
  void* library = ::dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL);
  if (!library) throw_error("osmesa: cannot load {} (Debian package libosmesa6): {}", kLibrary, ::dlerror());
  Api api;
#define MAPSIM_OSMESA_LOAD(name)                                            \
  api.name = reinterpret_cast<decltype(api.name)>(::dlsym(library, #name)); \
  if (!api.name) throw_error("osmesa: {} has no {}", kLibrary, #name);
  MAPSIM_OSMESA_FUNCTIONS(MAPSIM_OSMESA_LOAD)
#undef MAPSIM_OSMESA_LOAD
  // Mesa hands out every GL function by name, also those its library does not export.
#define MAPSIM_GL_LOAD(name)                                                        \
  api.name = reinterpret_cast<decltype(api.name)>(api.OSMesaGetProcAddress(#name)); \
  if (!api.name) throw_error("osmesa: OpenGL function {} is not available", #name);
  MAPSIM_GL_FUNCTIONS(MAPSIM_GL_LOAD)
#undef MAPSIM_GL_LOAD
  return api;
}

}  // namespace

const Api& api() {
  static const Api loaded = load();  // a failed load throws and is tried again by the next caller
  return loaded;
}

}  // namespace mapsim::osmesa
