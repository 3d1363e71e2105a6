// OSMesaGetProcAddress: a name resolves to the function this library exports
// under it, looked up in our own dynamic symbol table so the answer always
// matches the export list (cmake/softgl_exports.map) and never needs a table
// of its own.
#include <dlfcn.h>

#include <cstring>

#include "platform/osmesa_context.hpp"

namespace softgl::platform {
namespace {

// The loaded object that contains this code: libsoftgl.so.0, or the
// executable when the implementation is linked statically (unit tests).
struct SelfObject {
  void* handle = nullptr;
  const void* base = nullptr;
};

SelfObject findSelf() {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<const void*>(&OSMesaGetProcAddress), &info)) return {};
  void* handle = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
  // The main program is not found by its file name; dlopen(nullptr) is its handle.
  if (!handle) handle = dlopen(nullptr, RTLD_LAZY);
  return {handle, info.dli_fbase};
}

const SelfObject& self() {
  static const SelfObject s = findSelf();  // the handle stays open for the process
  return s;
}

bool hasOurPrefix(const char* name) {
  return std::strncmp(name, "gl", 2) == 0 || std::strncmp(name, "OSMesa", 6) == 0;
}

}  // namespace
}  // namespace softgl::platform

extern "C" GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
  using namespace softgl::platform;
  if (!funcName || !hasOurPrefix(funcName)) return nullptr;
  const SelfObject& s = self();
  if (!s.handle) return nullptr;
  void* sym = dlsym(s.handle, funcName);
  if (!sym) return nullptr;
  // dlsym also searches the object's dependencies ("glob" is in libc): only
  // a definition inside our own object counts.
  Dl_info info{};
  if (!dladdr(sym, &info) || info.dli_fbase != s.base) return nullptr;
  OSMESAproc proc;
  static_assert(sizeof(proc) == sizeof(sym));
  std::memcpy(&proc, &sym, sizeof(proc));
  return proc;
}
