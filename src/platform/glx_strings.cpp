// glXQueryExtension, glXQueryVersion, the GLX strings and glXGetProcAddress.
// The "server" strings are softgl's too: the X server takes no part in GLX.
#include <cstring>

#include "platform/glx_objects.hpp"
#include "platform/proc_lookup.hpp"

namespace softgl::platform::glx {
namespace {

constexpr const char* kVendor = "softgl";
constexpr const char* kVersion = "1.4";
// Keep in step with tools/gen_glx_header.py's EXTENSIONS.
constexpr const char* kExtensions =
    "GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address "
    "GLX_EXT_swap_control GLX_EXT_visual_info GLX_MESA_swap_control";

const char* stringFor(int name) {
  switch (name) {
    case GLX_VENDOR:
      return kVendor;
    case GLX_VERSION:
      return kVersion;
    case GLX_EXTENSIONS:
      return kExtensions;
    default:
      return nullptr;
  }
}

__GLXextFuncPtr procAddress(const GLubyte* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (!n || std::strncmp(n, "gl", 2) != 0) return nullptr;  // gl* and glX*
  return lookupExportedProc(n);
}

}  // namespace
}  // namespace softgl::platform::glx

using namespace softgl::platform::glx;

extern "C" {

GLAPI Bool GLAPIENTRY glXQueryExtension(Display* dpy, int* errorBase, int* eventBase) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return False;
  if (errorBase) *errorBase = info->errorBase;
  if (eventBase) *eventBase = info->eventBase;
  return True;
}

GLAPI Bool GLAPIENTRY glXQueryVersion(Display* dpy, int* major, int* minor) {
  if (!dpy) return False;
  if (major) *major = 1;
  if (minor) *minor = 4;
  return True;
}

GLAPI const char* GLAPIENTRY glXGetClientString(Display* dpy, int name) {
  return dpy ? stringFor(name) : nullptr;
}

GLAPI const char* GLAPIENTRY glXQueryServerString(Display* dpy, int screen, int name) {
  if (!dpy || screen < 0 || screen >= ScreenCount(dpy)) return nullptr;
  return stringFor(name);
}

GLAPI const char* GLAPIENTRY glXQueryExtensionsString(Display* dpy, int screen) {
  if (!dpy || screen < 0 || screen >= ScreenCount(dpy)) return nullptr;
  return kExtensions;
}

GLAPI __GLXextFuncPtr GLAPIENTRY glXGetProcAddress(const GLubyte* procName) {
  return procAddress(procName);
}

GLAPI __GLXextFuncPtr GLAPIENTRY glXGetProcAddressARB(const GLubyte* procName) {
  return procAddress(procName);
}

}  // extern "C"
