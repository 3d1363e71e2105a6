#include "platform/proc_lookup.hpp"

#include <dlfcn.h>

#include <cstring>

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
  if (!dladdr(reinterpret_cast<const void*>(&lookupExportedProc), &info)) return {};
  void* handle = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
  // The main program is not found by its file name; dlopen(nullptr) is its handle.
  if (!handle) handle = dlopen(nullptr, RTLD_LAZY);
  return {handle, info.dli_fbase};
}

const SelfObject& self() {
  static const SelfObject s = findSelf();  // the handle stays open for the process
  return s;
}

}  // namespace

ExportedProc lookupExportedProc(const char* name) {
  const SelfObject& s = self();
  if (!name || !s.handle) return nullptr;
  void* sym = dlsym(s.handle, name);
  if (!sym) return nullptr;
  // dlsym also searches the object's dependencies ("glob" is in libc): only
  // a definition inside our own object counts.
  Dl_info info{};
  if (!dladdr(sym, &info) || info.dli_fbase != s.base) return nullptr;
  ExportedProc proc;
  static_assert(sizeof(proc) == sizeof(sym));
  std::memcpy(&proc, &sym, sizeof(proc));
  return proc;
}

}  // namespace softgl::platform
