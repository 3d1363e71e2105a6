// The calling thread's current OSMesa context. The GL layer keeps its own
// current state::Context; this slot remembers which OSMesa handle owns it so
// that OSMesaGetCurrentContext can answer, and is trusted only while the two
// agree (another platform layer may have made a different context current).
#include "platform/osmesa_context.hpp"

namespace softgl::platform {

namespace {
thread_local OSMesaContext tCurrent = nullptr;
}  // namespace

OSMesaContext currentOSMesaContext() {
  if (tCurrent && state::currentContext() == &tCurrent->gl) return tCurrent;
  return nullptr;
}

void makeCurrent(OSMesaContext ctx) {
  tCurrent = ctx;
  state::setCurrentContext(ctx ? &ctx->gl : nullptr);
}

void releaseIfCurrent(OSMesaContext ctx) {
  if (state::currentContext() == &ctx->gl) state::setCurrentContext(nullptr);
  if (tCurrent == ctx) tCurrent = nullptr;
}

}  // namespace softgl::platform

extern "C" GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) {
  return softgl::platform::currentOSMesaContext();
}
