#pragma once
// The object behind an OSMesaContext handle and the helpers the OSMesa entry
// points share. The struct lives in the global namespace because the public
// header names it (typedef struct osmesa_context* OSMesaContext).
#include <cstdint>
#include <optional>
#include <vector>

#include "GL/osmesa.h"
#include "raster/framebuffer.hpp"
#include "state/core/context.hpp"

struct osmesa_context {
  osmesa_context(GLenum fmt, const softgl::state::ContextConfig& config)
      : format(fmt), gl(config) {}

  GLenum format;  // OSMESA_RGBA ... OSMESA_RGB_565, fixed at creation
  softgl::state::Context gl;
  softgl::raster::Framebuffer framebuffer;

  // The binding of the last successful OSMesaMakeCurrent (buffer null: never bound).
  void* buffer = nullptr;
  GLenum type = 0;
  int bytesPerPixel = 0;
  int width = 0, height = 0;
  int rowLength = 0;  // OSMESA_ROW_LENGTH in pixels as the user set it; 0 means the width
  bool yUp = true;    // OSMESA_Y_UP
  // OSMesaGetDepthBuffer of a 16-bit depth buffer hands out 2-byte values, as
  // Mesa does; the raster layer stores 32-bit ones, so this copy is what the
  // pointer shows, refreshed by every later glFlush/glFinish (when Mesa's
  // values are final too) and OSMesaGetDepthBuffer.
  std::vector<uint16_t> depth16;
  bool depth16Exported = false;
};

namespace softgl::platform {

// Largest drawable side (OSMESA_MAX_WIDTH/HEIGHT); Mesa's value.
constexpr int kMaxDrawableSize = 16384;

// The GL version contexts implement (GL_VERSION's, a unit test keeps them in
// step); OSMesaCreateContextAttribs refuses newer requests.
constexpr int kContextMajorVersion = 1;
constexpr int kContextMinorVersion = 5;

// What a context is created with, after OSMesaCreateContext{Ext,Attribs}
// arguments have been parsed.
struct ContextRequest {
  GLenum format = OSMESA_RGBA;
  int depthBits = 0, stencilBits = 0, accumBits = 0;
  int profile = OSMESA_COMPAT_PROFILE;
  int majorVersion = 1, minorVersion = 0;
};

// Parses a 0-terminated (attribute, value) list; nullopt on an unknown attribute.
std::optional<ContextRequest> parseContextAttribs(const int* attribs);

// A context for `request` sharing display lists with `share` (may be null);
// null if the request cannot be met.
OSMesaContext createContext(const ContextRequest& request, OSMesaContext share);

// The user-memory layout of a (format, type) pair; nullopt if not supported.
struct BufferLayout {
  raster::ColorFormat format;
  int bytesPerPixel;
};
std::optional<BufferLayout> colorFormatFor(GLenum format, GLenum type);
bool isSupportedFormat(GLenum format);

// The calling thread's current OSMesa context (null if none, or if the
// current GL context is not an OSMesa one).
OSMesaContext currentOSMesaContext();
// Makes ctx (may be null) the calling thread's current context.
void makeCurrent(OSMesaContext ctx);
// Releases ctx if it is current on the calling thread, so that destroying it
// leaves no dangling current pointer.
void releaseIfCurrent(OSMesaContext ctx);

// Points ctx's colour buffer at its bound memory with the current row length
// and orientation and tells the GL context the drawable changed.
void applyColorLayout(osmesa_context& ctx);

// Copies the depth buffer into ctx.depth16 (16-bit depth buffers).
void refreshDepth16(osmesa_context& ctx);

}  // namespace softgl::platform
