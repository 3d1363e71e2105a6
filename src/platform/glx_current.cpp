// The calling thread's current GLX context and drawables: glXMakeCurrent,
// glXMakeContextCurrent, glXGetCurrent*, and what presents a drawable:
// glXSwapBuffers, glFlush/glFinish on single-buffered drawables, glXWaitGL.
#include "platform/glx_objects.hpp"
#include "state/core/validate.hpp"

namespace softgl::platform::glx {
namespace {

struct Current {
  GLXContext context = nullptr;
  Display* display = nullptr;
  GLXDrawable draw = None, read = None;
};
thread_local Current tCurrent;

// Whether flushing ctx shows its drawing: it draws into the front buffer (the
// only one of a single-buffered drawable; of a double-buffered one with
// glDrawBuffer(GL_FRONT*)). Back-buffer drawing shows at glXSwapBuffers.
bool drawsToFront(GLXContext ctx) {
  if (!ctx->draw) return false;
  return !ctx->draw->config->doubleBuffer ||
         (state::drawBuffersOf(ctx->gl) & raster::kDrawFront) != 0;
}

void presentOnFlush(state::Context&, void* owner) {
  auto* ctx = static_cast<GLXContext>(owner);
  std::lock_guard lock(glxMutex());
  if (drawsToFront(ctx)) present(*ctx->draw);
}

void release(GlxDrawable* d) {
  if (!d) return;
  if (--d->currentCount == 0 && d->destroyRequested) destroyDrawable(*d);
}

// Unbinds the calling thread's context (flushing it, as GLX says), freeing
// whatever was destroyed while it was current.
void releaseCurrent() {
  GLXContext old = tCurrent.context;
  if (!old) return;
  if (drawsToFront(old)) present(*old->draw);
  old->current = false;
  old->gl.onFlush = nullptr;
  GlxDrawable* draw = old->draw;
  GlxDrawable* read = old->read;
  old->draw = old->read = nullptr;
  if (draw) softgl::state::bindFramebuffer(old->gl, nullptr);
  release(draw);
  if (read != draw) release(read);
  tCurrent = Current{};
  softgl::state::setCurrentContext(nullptr);
  if (old->destroyRequested) deleteContext(old);
}

// The drawable for a GLX drawable XID; a plain X window gets one made with
// the context's configuration. Null after reporting the error.
GlxDrawable* drawableFor(DisplayInfo& info, GLXDrawable id, GLXContext ctx, int op) {
  if (GlxDrawable* d = findDrawable(info, id)) {
    // GLX: the drawable must have the buffers the context was made for.
    const __GLXFBConfigRec& a = *d->config;
    const __GLXFBConfigRec& b = ctx->config;
    if (a.screen != b.screen || a.format != b.format || a.doubleBuffer != b.doubleBuffer ||
        a.depthBits != b.depthBits || a.stencilBits != b.stencilBits ||
        a.accumBits != b.accumBits) {
      coreError(info, BadMatch, op, id);
      return nullptr;
    }
    return d;
  }
  XWindowAttributes attrs{};
  const bool isWindow =
      withErrorsTrapped(info.dpy, [&] { return XGetWindowAttributes(info.dpy, id, &attrs) != 0; });
  if (!isWindow) {
    glxError(info, GLXBadDrawable, op, id);
    return nullptr;
  }
  const __GLXFBConfigRec* config = nullptr;
  for (const auto& c : info.configs)
    if (c->id == ctx->config.id) config = c.get();
  if (!config || XVisualIDFromVisual(attrs.visual) != config->visualId) {
    coreError(info, BadMatch, op, id);  // the window's visual is not the context's
    return nullptr;
  }
  auto d = std::make_unique<GlxDrawable>();
  d->kind = GlxDrawable::Kind::Window;
  d->id = d->target = id;
  d->config = config;
  d->display = &info;
  GlxDrawable* raw = d.get();
  info.drawables.emplace(id, std::move(d));
  return raw;
}

Bool makeCurrent(Display* dpy, GLXDrawable drawId, GLXDrawable readId, GLXContext ctx, int op) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return False;
  if (!ctx) {
    if (drawId != None || readId != None) {
      coreError(*info, BadMatch, op, drawId != None ? drawId : readId);
      return False;
    }
    releaseCurrent();
    return True;
  }
  if (!isLiveContext(ctx) || ctx->destroyRequested) {
    glxError(*info, GLXBadContext, op, 0);
    return False;
  }
  if (drawId == None || readId == None) {
    coreError(*info, BadMatch, op, 0);
    return False;
  }
  if (ctx->current && ctx != tCurrent.context) {
    coreError(*info, BadAccess, op, 0);  // current on another thread
    return False;
  }
  GlxDrawable* draw = drawableFor(*info, drawId, ctx, op);
  if (!draw) return False;
  // GLX 1.4 §3.3.7: pixels are read from `read` (glReadPixels, glCopyPixels,
  // glCopyTex*), everything else draws into `draw`.
  GlxDrawable* read = readId == drawId ? draw : drawableFor(*info, readId, ctx, op);
  if (!read) return False;
  for (GlxDrawable* d : {draw, read}) {
    if (d->destroyRequested) {
      glxError(*info, GLXBadDrawable, op, d->id);
      return False;
    }
    followWindowSize(*d);
    if (!d->image && d->kind != GlxDrawable::Kind::Pbuffer) {
      coreError(*info, BadAlloc, op, d->id);
      return False;
    }
  }
  // Before releasing: the old binding may hold the same drawables.
  ++draw->currentCount;
  if (read != draw) ++read->currentCount;
  releaseCurrent();
  ctx->current = true;
  ctx->draw = draw;
  ctx->read = read;
  ctx->gl.onFlush = presentOnFlush;
  ctx->gl.flushOwner = ctx;
  tCurrent = {ctx, dpy, drawId, readId};
  softgl::state::setCurrentContext(&ctx->gl);
  softgl::state::bindFramebuffer(ctx->gl, &draw->framebuffer);
  softgl::state::bindReadFramebuffer(ctx->gl, &read->framebuffer);
  return True;
}

}  // namespace

GLXContext currentContext() {
  return tCurrent.context;
}

}  // namespace softgl::platform::glx

using namespace softgl::platform::glx;

extern "C" {

GLAPI Bool GLAPIENTRY glXMakeCurrent(Display* dpy, GLXDrawable drawable, GLXContext ctx) {
  return makeCurrent(dpy, drawable, drawable, ctx, X_GLXMakeCurrent);
}

GLAPI Bool GLAPIENTRY glXMakeContextCurrent(Display* dpy, GLXDrawable draw, GLXDrawable read,
                                            GLXContext ctx) {
  return makeCurrent(dpy, draw, read, ctx, X_GLXMakeContextCurrent);
}

GLAPI GLXContext GLAPIENTRY glXGetCurrentContext(void) {
  return tCurrent.context;
}
GLAPI GLXDrawable GLAPIENTRY glXGetCurrentDrawable(void) {
  return tCurrent.draw;
}
GLAPI GLXDrawable GLAPIENTRY glXGetCurrentReadDrawable(void) {
  return tCurrent.read;
}
GLAPI Display* GLAPIENTRY glXGetCurrentDisplay(void) {
  return tCurrent.display;
}

GLAPI void GLAPIENTRY glXWaitGL(void) {
  // GL has finished when its calls return; a single-buffered drawable is
  // shown so that X drawing after this call lands on top of it.
  std::lock_guard lock(glxMutex());
  GLXContext ctx = tCurrent.context;
  if (ctx && drawsToFront(ctx)) present(*ctx->draw);
}

GLAPI void GLAPIENTRY glXWaitX(void) {
  if (tCurrent.display) XSync(tCurrent.display, False);
}

}  // extern "C"
