#include "raster/gl_api.h"

#include <dlfcn.h>

#include <mutex>
#include <string>

#include "core/errors.h"

namespace inkline {

#define INKLINE_DEFINE_POINTER(name) decltype(&::name) name = nullptr;
INKLINE_OSMESA_FUNCTIONS(INKLINE_DEFINE_POINTER)
INKLINE_GL_FUNCTIONS(INKLINE_DEFINE_POINTER)
#undef INKLINE_DEFINE_POINTER

namespace {

// The soname Debian's libosmesa6 installs, then the development link as a fallback.
constexpr const char* kLibraries[] = {"libOSMesa.so.8", "libOSMesa.so"};

bool loaded = false;

void load() {
  void* lib = nullptr;
  std::string why;
  for (const char* name : kLibraries) {
    // Never closed: the context and its objects live until the process ends.
    lib = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (lib) break;
    if (const char* e = dlerror()) why = e;
  }
  if (!lib)
    throw InternalError("inkline: cannot load OSMesa for the OpenGL images (" + why +
                        "); install the Debian package libosmesa6");
  auto symbol = [&](const char* name) -> void* {
    void* p = dlsym(lib, name);
    if (!p && OSMesaGetProcAddress) p = reinterpret_cast<void*>(OSMesaGetProcAddress(name));
    if (!p) throw InternalError(std::string("inkline: libOSMesa has no ") + name);
    return p;
  };
#define INKLINE_LOAD_POINTER(name) name = reinterpret_cast<decltype(name)>(symbol(#name));
  INKLINE_OSMESA_FUNCTIONS(INKLINE_LOAD_POINTER)
  INKLINE_GL_FUNCTIONS(INKLINE_LOAD_POINTER)
#undef INKLINE_LOAD_POINTER
  loaded = true;
}

}  // namespace

void load_gl_api() {
  static std::once_flag once;
  std::call_once(once, load);
}

bool gl_api_loaded() { return loaded; }

}  // namespace inkline
