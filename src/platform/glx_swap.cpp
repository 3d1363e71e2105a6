// glXSwapBuffers and the swap interval (GLX_EXT_swap_control,
// GLX_MESA_swap_control). softgl has no display refresh to wait for: an
// interval of N spaces swaps at least N periods of a 60 Hz refresh apart, so
// a program asking for vsync runs at the rate it would on a 60 Hz screen.
// vblank_mode=0 in the environment (the variable Mesa reads) makes 0 the
// default interval, for measuring.
#include <climits>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "platform/glx_objects.hpp"

namespace softgl::platform::glx {
namespace {

constexpr std::chrono::nanoseconds kRefreshPeriod{16'666'667};
constexpr int kMaxSwapInterval = 60;

void throttle(GlxDrawable& d) {
  using Clock = std::chrono::steady_clock;
  const auto now = Clock::now();
  if (d.swapInterval > 0 && d.lastSwap != Clock::time_point{}) {
    const auto due = d.lastSwap + kRefreshPeriod * d.swapInterval;
    if (now < due) {
      std::this_thread::sleep_until(due);
      d.lastSwap = due;
      return;
    }
  }
  d.lastSwap = now;
}

}  // namespace

int defaultSwapInterval() {
  const char* mode = std::getenv("vblank_mode");
  return mode && std::strcmp(mode, "0") == 0 ? 0 : 1;
}

int maxSwapInterval() {
  return kMaxSwapInterval;
}

}  // namespace softgl::platform::glx

using namespace softgl::platform::glx;

extern "C" {

GLAPI void GLAPIENTRY glXSwapBuffers(Display* dpy, GLXDrawable drawable) {
  std::unique_lock lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return;
  GlxDrawable* d = findDrawable(*info, drawable);
  if (!d) {
    glxError(*info, GLXBadDrawable, X_GLXSwapBuffers, drawable);
    return;
  }
  // GLX 1.4 §3.3.10: no effect on single-buffered drawables and pixmaps. A
  // pbuffer's back becomes its front; nothing is shown.
  if (!d->config->doubleBuffer || d->kind == GlxDrawable::Kind::Pixmap) return;
  copyBackToFront(*d);
  if (d->kind == GlxDrawable::Kind::Pbuffer) return;
  throttle(*d);
  present(*d);
  // A resized window gets buffers of its new size before the next frame.
  followWindowSize(*d);
}

GLAPI void GLAPIENTRY glXSwapIntervalEXT(Display* dpy, GLXDrawable drawable, int interval) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return;
  GlxDrawable* d = findDrawable(*info, drawable);
  if (interval < 0) {
    coreError(*info, BadValue, X_GLXChangeDrawableAttributes, static_cast<XID>(interval));
    return;
  }
  if (!d || (d->kind != GlxDrawable::Kind::Window && d->kind != GlxDrawable::Kind::GlxWindow)) {
    coreError(*info, BadWindow, X_GLXChangeDrawableAttributes, drawable);
    return;
  }
  d->swapInterval = interval > kMaxSwapInterval ? kMaxSwapInterval : interval;
}

GLAPI int GLAPIENTRY glXSwapIntervalMESA(unsigned int interval) {
  std::lock_guard lock(glxMutex());
  GLXContext ctx = currentContext();
  if (!ctx || !ctx->draw) return GLX_BAD_CONTEXT;
  if (interval > static_cast<unsigned>(INT_MAX)) return GLX_BAD_VALUE;
  const int value = static_cast<int>(interval);
  ctx->draw->swapInterval = value > kMaxSwapInterval ? kMaxSwapInterval : value;
  return 0;
}

GLAPI int GLAPIENTRY glXGetSwapIntervalMESA(void) {
  std::lock_guard lock(glxMutex());
  GLXContext ctx = currentContext();
  return ctx && ctx->draw ? ctx->draw->swapInterval : 0;
}

}  // extern "C"
