#include "state/core/context.hpp"

namespace softgl::state {

namespace {
// initial-exec: one TLS slot in the static block, no __tls_get_addr per call.
thread_local Context* tCurrent __attribute__((tls_model("initial-exec"))) = nullptr;
}  // namespace

Context* currentContext() {
  return tCurrent;
}
void setCurrentContext(Context* ctx) {
  tCurrent = ctx;
  // Shared texture objects may have changed while ctx was not current.
  if (ctx && ctx->texture.objects.shared()) ctx->dirty |= kDirtyTexture;
}

Context::Context(const ContextConfig& cfg) : config(cfg) {
  // GL 1.5 §4.2.1: the initial draw and read buffer is BACK when there is one.
  if (cfg.doubleBuffer) colorBuffer.drawBuffer = colorBuffer.readBuffer = GL_BACK;
}

}  // namespace softgl::state
