// GLX contexts: glXCreateContext, glXCreateNewContext,
// glXCreateContextAttribsARB (GLX_ARB_create_context{,_profile}),
// glXDestroyContext, glXCopyContext, glXIsDirect, glXQueryContext.
#include <new>

#include "platform/glx_objects.hpp"

namespace softgl::platform::glx {
namespace {

constexpr int kCompatProfileBit = GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB;
constexpr int kCoreProfileBit = GLX_CONTEXT_CORE_PROFILE_BIT_ARB;

// The GL versions that exist (ARB_create_context: any other is BadMatch).
bool isGLVersion(int major, int minor) {
  switch (major) {
    case 1:
      return minor >= 0 && minor <= 5;
    case 2:
      return minor >= 0 && minor <= 1;
    case 3:
      return minor >= 0 && minor <= 3;
    case 4:
      return minor >= 0 && minor <= 6;
    default:
      return major > 4 && minor >= 0;
  }
}

bool implemented(int major, int minor) {
  return major < kContextMajorVersion ||
         (major == kContextMajorVersion && minor <= kContextMinorVersion);
}

GLXContext create(DisplayInfo& info, const __GLXFBConfigRec& config, GLXContext share,
                  int renderType, int minorOpcode) {
  if (share && !isLiveContext(share)) {
    glxError(info, GLXBadContext, minorOpcode, 0);
    return nullptr;
  }
  if (share && share->config.screen != config.screen) {
    coreError(info, BadMatch, minorOpcode, 0);
    return nullptr;
  }
  state::ContextConfig cfg;
  cfg.depthBits = config.depthBits;
  cfg.stencilBits = config.stencilBits;
  cfg.accumBits = config.accumBits;
  cfg.doubleBuffer = config.doubleBuffer;
  GLXContext ctx = nullptr;
  try {
    ctx = new __GLXcontextRec(cfg);
  } catch (const std::bad_alloc&) {
    coreError(info, BadAlloc, minorOpcode, 0);
    return nullptr;
  }
  ctx->dpy = info.dpy;
  ctx->config = config;
  ctx->renderType = renderType;
  // GLX 1.4 §3.3.7: display lists and texture objects are shared (and
  // buffer objects, GL 1.5 appendix D).
  if (share) {
    ctx->gl.lists.table = share->gl.lists.table;
    ctx->gl.texture.objects.names = share->gl.texture.objects.names;
    ctx->gl.buffers.names = share->gl.buffers.names;
  }
  registerContext(ctx);
  return ctx;
}

}  // namespace

void deleteContext(GLXContext ctx) {
  unregisterContext(ctx);
  delete ctx;
}

}  // namespace softgl::platform::glx

using namespace softgl::platform::glx;

extern "C" {

GLAPI GLXContext GLAPIENTRY glXCreateContext(Display* dpy, XVisualInfo* vis, GLXContext shareList,
                                             Bool) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return nullptr;
  const __GLXFBConfigRec* c = vis ? configForVisual(*info, vis->visualid) : nullptr;
  if (!c) {
    coreError(*info, BadValue, X_GLXCreateContext, vis ? vis->visualid : 0);
    return nullptr;
  }
  return create(*info, *c, shareList, GLX_RGBA_TYPE, X_GLXCreateContext);
}

GLAPI GLXContext GLAPIENTRY glXCreateNewContext(Display* dpy, GLXFBConfig config, int renderType,
                                                GLXContext shareList, Bool) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return nullptr;
  const __GLXFBConfigRec* c = findConfig(*info, config);
  if (!c) {
    glxError(*info, GLXBadFBConfig, X_GLXCreateNewContext, 0);
    return nullptr;
  }
  if (renderType != GLX_RGBA_TYPE && renderType != GLX_COLOR_INDEX_TYPE) {
    coreError(*info, BadValue, X_GLXCreateNewContext, static_cast<XID>(renderType));
    return nullptr;
  }
  if (renderType == GLX_COLOR_INDEX_TYPE) {  // no config of ours supports colour index
    coreError(*info, BadMatch, X_GLXCreateNewContext, 0);
    return nullptr;
  }
  return create(*info, *c, shareList, renderType, X_GLXCreateNewContext);
}

GLAPI GLXContext GLAPIENTRY glXCreateContextAttribsARB(Display* dpy, GLXFBConfig config,
                                                       GLXContext shareContext, Bool,
                                                       const int* attribs) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return nullptr;
  const int op = X_GLXCreateContextAttribsARB;
  int major = 1, minor = 0, flags = 0, profile = kCoreProfileBit, renderType = GLX_RGBA_TYPE;
  for (const int* a = attribs; a && a[0] != None; a += 2) {
    switch (a[0]) {
      case GLX_CONTEXT_MAJOR_VERSION_ARB:
        major = a[1];
        break;
      case GLX_CONTEXT_MINOR_VERSION_ARB:
        minor = a[1];
        break;
      case GLX_CONTEXT_FLAGS_ARB:
        flags = a[1];
        break;
      case GLX_CONTEXT_PROFILE_MASK_ARB:
        profile = a[1];
        break;
      case GLX_RENDER_TYPE:
        renderType = a[1];
        break;
      default:
        coreError(*info, BadValue, op, static_cast<XID>(a[0]));
        return nullptr;
    }
  }
  const __GLXFBConfigRec* c = findConfig(*info, config);
  if (!c) {
    glxError(*info, GLXBadFBConfig, op, 0);
    return nullptr;
  }
  const int knownFlags = GLX_CONTEXT_DEBUG_BIT_ARB | GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB;
  if (flags & ~knownFlags) {
    coreError(*info, BadValue, op, static_cast<XID>(flags));
    return nullptr;
  }
  // The profile mask matters from GL 3.2 on; it must still name one profile.
  if (major > 3 || (major == 3 && minor >= 2)) {
    if (profile != kCoreProfileBit && profile != kCompatProfileBit) {
      glxError(*info, GLXBadProfileARB, op, 0);
      return nullptr;
    }
  }
  if (!isGLVersion(major, minor) || !implemented(major, minor) ||
      ((flags & GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB) && major < 3)) {
    coreError(*info, BadMatch, op, 0);
    return nullptr;
  }
  if (renderType != GLX_RGBA_TYPE) {
    coreError(*info, renderType == GLX_COLOR_INDEX_TYPE ? BadMatch : BadValue, op, 0);
    return nullptr;
  }
  // The debug flag is accepted: GL 1.x has no debug output to enable.
  return create(*info, *c, shareContext, renderType, op);
}

GLAPI void GLAPIENTRY glXDestroyContext(Display* dpy, GLXContext ctx) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return;
  if (!isLiveContext(ctx)) {
    glxError(*info, GLXBadContext, X_GLXDestroyContext, 0);
    return;
  }
  if (ctx->current) {
    ctx->destroyRequested = true;  // freed when it stops being current
    return;
  }
  deleteContext(ctx);
}

GLAPI Bool GLAPIENTRY glXIsDirect(Display* dpy, GLXContext ctx) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return False;
  if (!isLiveContext(ctx)) {
    glxError(*info, GLXBadContext, X_GLXIsDirect, 0);
    return False;
  }
  return True;  // rendering happens in this process
}

GLAPI int GLAPIENTRY glXQueryContext(Display* dpy, GLXContext ctx, int attribute, int* value) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return GLX_NO_EXTENSION;
  if (!isLiveContext(ctx)) {
    glxError(*info, GLXBadContext, X_GLXQueryContext, 0);
    return GLX_BAD_CONTEXT;
  }
  if (!value) return GLX_BAD_VALUE;
  switch (attribute) {
    case GLX_FBCONFIG_ID:
      *value = ctx->config.id;
      return Success;
    case GLX_RENDER_TYPE:
      *value = ctx->renderType;
      return Success;
    case GLX_SCREEN:
      *value = ctx->config.screen;
      return Success;
    default:
      return GLX_BAD_ATTRIBUTE;
  }
}

GLAPI void GLAPIENTRY glXCopyContext(Display* dpy, GLXContext src, GLXContext dst,
                                     unsigned long mask) {
  std::lock_guard lock(glxMutex());
  DisplayInfo* info = displayInfo(dpy);
  if (!info) return;
  if (!isLiveContext(src) || !isLiveContext(dst)) {
    glxError(*info, GLXBadContext, X_GLXCopyContext, 0);
    return;
  }
  if (dst->current) {
    coreError(*info, BadAccess, X_GLXCopyContext, 0);
    return;
  }
  if (src == dst || src->config.screen != dst->config.screen) {
    coreError(*info, BadMatch, X_GLXCopyContext, 0);
    return;
  }
  // The state glPushAttrib would save with this mask, pushed on src and
  // popped on dst, each around its own (untouched) stack and error flag.
  namespace state = softgl::state;
  auto srcStack = std::move(src->gl.attribStack);
  auto dstStack = std::move(dst->gl.attribStack);
  const GLenum srcError = src->gl.error, dstError = dst->gl.error;
  const bool srcInside = src->gl.insideBeginEnd;
  src->gl.attribStack.clear();
  dst->gl.attribStack.clear();
  src->gl.insideBeginEnd = false;
  state::pushAttrib(src->gl, static_cast<GLbitfield>(mask));
  dst->gl.attribStack = std::move(src->gl.attribStack);
  state::popAttrib(dst->gl);
  src->gl.attribStack = std::move(srcStack);
  dst->gl.attribStack = std::move(dstStack);
  src->gl.error = srcError;
  dst->gl.error = dstError;
  src->gl.insideBeginEnd = srcInside;
  dst->gl.dirty = softgl::state::kDirtyAll;
}

}  // extern "C"
