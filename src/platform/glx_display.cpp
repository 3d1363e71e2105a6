// The per-Display record, the registry of live contexts and X error reports.
#include <unordered_set>

#include "platform/glx_objects.hpp"
// XESetCloseDisplay is declared with the extension-writer calls.
#include <X11/Xlibint.h>

namespace softgl::platform::glx {
namespace {

std::unordered_map<Display*, std::unique_ptr<DisplayInfo>>& displays() {
  static auto* d = new std::unordered_map<Display*, std::unique_ptr<DisplayInfo>>();
  return *d;  // never destroyed: atexit order must not matter
}

std::unordered_set<GLXContext>& contexts() {
  static auto* c = new std::unordered_set<GLXContext>();
  return *c;
}

// XCloseDisplay: the drawables go with the connection; contexts stay (their
// config is a copy) but lose the drawables they were bound to.
int onCloseDisplay(Display* dpy, XExtCodes*) {
  std::lock_guard lock(glxMutex());
  auto it = displays().find(dpy);
  if (it == displays().end()) return 0;
  for (GLXContext ctx : contexts()) {
    if (ctx->dpy != dpy) continue;
    if (ctx->draw || ctx->read) state::bindFramebuffer(ctx->gl, nullptr);
    ctx->draw = ctx->read = nullptr;
  }
  displays().erase(it);
  return 0;
}

void sendError(Display* dpy, int code, int majorOpcode, int minorOpcode, XID resource) {
  XErrorEvent ev{};
  ev.type = 0;  // X_Error
  ev.display = dpy;
  ev.resourceid = resource;
  ev.serial = NextRequest(dpy) - 1;
  ev.error_code = static_cast<unsigned char>(code);
  ev.request_code = static_cast<unsigned char>(majorOpcode);
  ev.minor_code = static_cast<unsigned char>(minorOpcode);
  // Xlib has no call that reports a client-made error; the installed handler
  // is read by swapping it out and back (the default one exits, as for any
  // X error the program does not handle).
  XErrorHandler handler = XSetErrorHandler(nullptr);
  XSetErrorHandler(handler);
  if (handler) handler(dpy, &ev);
}

thread_local bool tTrappedError = false;
int recordError(Display*, XErrorEvent*) {
  tTrappedError = true;
  return 0;
}

}  // namespace

bool withErrorsTrapped(Display* dpy, const std::function<bool()>& fn) {
  XSync(dpy, False);  // earlier requests' errors belong to the program
  tTrappedError = false;
  XErrorHandler old = XSetErrorHandler(recordError);
  bool ok = fn();
  XSync(dpy, False);
  XSetErrorHandler(old);
  return ok && !tTrappedError;
}

void framebufferChanged(GlxDrawable& d) {
  for (GLXContext ctx : contexts()) {
    if (ctx->draw != &d) continue;
    state::bindFramebuffer(ctx->gl, &d.framebuffer);
    if (ctx->read && ctx->read != &d) state::bindReadFramebuffer(ctx->gl, &ctx->read->framebuffer);
  }
}

std::recursive_mutex& glxMutex() {
  static auto* m = new std::recursive_mutex();
  return *m;
}

DisplayInfo* displayInfo(Display* dpy) {
  if (!dpy) return nullptr;
  auto& all = displays();
  auto it = all.find(dpy);
  if (it != all.end()) return it->second.get();
  auto info = std::make_unique<DisplayInfo>();
  info->dpy = dpy;
  int first = 0;
  info->hasShm = XShmQueryExtension(dpy) == True;
  if (!XQueryExtension(dpy, GLX_EXTENSION_NAME, &info->majorOpcode, &first, &info->errorBase))
    info->majorOpcode = info->errorBase = 0;
  info->eventBase = first;
  info->codes = XAddExtension(dpy);
  if (info->codes) XESetCloseDisplay(dpy, info->codes->extension, onCloseDisplay);
  buildConfigs(*info);
  DisplayInfo* raw = info.get();
  all.emplace(dpy, std::move(info));
  return raw;
}

void glxError(DisplayInfo& info, int glxCode, int minorOpcode, XID resource) {
  sendError(info.dpy, info.errorBase + glxCode, info.majorOpcode, minorOpcode, resource);
}

void coreError(DisplayInfo& info, int code, int minorOpcode, XID resource) {
  sendError(info.dpy, code, info.majorOpcode, minorOpcode, resource);
}

bool isLiveContext(GLXContext ctx) {
  return ctx && contexts().count(ctx) != 0;
}
void registerContext(GLXContext ctx) {
  contexts().insert(ctx);
}
void unregisterContext(GLXContext ctx) {
  contexts().erase(ctx);
}

}  // namespace softgl::platform::glx
