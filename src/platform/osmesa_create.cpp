// OSMesaCreateContext{,Ext,Attribs} and OSMesaDestroyContext.
#include <new>

#include "platform/osmesa_context.hpp"

namespace softgl::platform {

namespace {

// The buffer sizes we offer for a request of n bits (n >= 0): the smallest
// stored size that holds n, else the largest (Mesa too accepts any size).
// Depth is stored in 16, 24 or 32 bits, stencil in 8. Accumulation is stored
// as float, which holds at least 16 bits per channel; like Mesa we report 16.
int depthBitsFor(int n) {
  return n == 0 ? 0 : n <= 16 ? 16 : n <= 24 ? 24 : 32;
}
int stencilBitsFor(int n) {
  return n == 0 ? 0 : 8;
}
int accumBitsFor(int n) {
  return n == 0 ? 0 : 16;
}

bool versionSupported(int major, int minor) {
  if (major < 1 || minor < 0) return false;
  return major < kContextMajorVersion ||
         (major == kContextMajorVersion && minor <= kContextMinorVersion);
}

}  // namespace

std::optional<ContextRequest> parseContextAttribs(const int* attribs) {
  ContextRequest r;
  for (const int* a = attribs; a && a[0] != 0; a += 2) {
    const int value = a[1];
    switch (a[0]) {
      case OSMESA_FORMAT:
        r.format = static_cast<GLenum>(value);
        break;
      case OSMESA_DEPTH_BITS:
        r.depthBits = value;
        break;
      case OSMESA_STENCIL_BITS:
        r.stencilBits = value;
        break;
      case OSMESA_ACCUM_BITS:
        r.accumBits = value;
        break;
      case OSMESA_PROFILE:
        r.profile = value;
        break;
      case OSMESA_CONTEXT_MAJOR_VERSION:
        r.majorVersion = value;
        break;
      case OSMESA_CONTEXT_MINOR_VERSION:
        r.minorVersion = value;
        break;
      default:
        return std::nullopt;
    }
  }
  return r;
}

OSMesaContext createContext(const ContextRequest& r, OSMesaContext share) {
  if (!isSupportedFormat(r.format)) return nullptr;
  if (r.depthBits < 0 || r.stencilBits < 0 || r.accumBits < 0) return nullptr;
  // Only the compatibility profile: a core profile has no GL 1.x.
  if (r.profile != OSMESA_COMPAT_PROFILE) return nullptr;
  if (!versionSupported(r.majorVersion, r.minorVersion)) return nullptr;

  state::ContextConfig config;
  config.depthBits = depthBitsFor(r.depthBits);
  config.stencilBits = stencilBitsFor(r.stencilBits);
  config.accumBits = accumBitsFor(r.accumBits);
  config.doubleBuffer = false;

  auto* ctx = new (std::nothrow) osmesa_context(r.format, config);
  if (!ctx) return nullptr;
  ctx->framebuffer.depth.bits = config.depthBits;
  ctx->framebuffer.stencil.bits = config.stencilBits;
  ctx->framebuffer.accum.bits = config.accumBits;
  if (share) {  // display lists, texture objects and buffer objects (GL 1.5 appendix D)
    ctx->gl.lists.table = share->gl.lists.table;
    ctx->gl.texture.objects.names = share->gl.texture.objects.names;
    ctx->gl.buffers.names = share->gl.buffers.names;
  }
  return ctx;
}

}  // namespace softgl::platform

using softgl::platform::ContextRequest;

extern "C" {

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
  return OSMesaCreateContextExt(format, 24, 8, 0, sharelist);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits,
                                                      GLint stencilBits, GLint accumBits,
                                                      OSMesaContext sharelist) {
  ContextRequest r;
  r.format = format;
  r.depthBits = depthBits;
  r.stencilBits = stencilBits;
  r.accumBits = accumBits;
  try {
    return softgl::platform::createContext(r, sharelist);
  } catch (...) {  // allocation inside the GL context's state
    return nullptr;
  }
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribList,
                                                          OSMesaContext sharelist) {
  const auto r = softgl::platform::parseContextAttribs(attribList);
  if (!r) return nullptr;
  try {
    return softgl::platform::createContext(*r, sharelist);
  } catch (...) {
    return nullptr;
  }
}

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
  if (!ctx) return;
  softgl::platform::releaseIfCurrent(ctx);
  delete ctx;
}

}  // extern "C"
