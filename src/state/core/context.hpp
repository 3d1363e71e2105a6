#pragma once
// The GL context: every piece of GL state, the error flag, the immediate-mode
// batch and the objects of the lower layers it drives. One per OSMesa/GLX
// context; never a global. Semantics are in the per-area files (state/*.cpp),
// which are free functions over Context.
#include <cstdint>

#include "pipeline/pipeline.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/primitive.hpp"
#include "pipeline/vertex_batch.hpp"
#include "raster/framebuffer.hpp"
#include "raster/plan.hpp"
#include "raster/rasterizer.hpp"
#include "state/attrib/frame.hpp"
#include "state/vertex/buffer_object_state.hpp"
#include "state/lists/list_state.hpp"
#include "state/lists/evaluator_state.hpp"
#include "state/fragment/operations_state.hpp"
#include "state/core/gl_types.hpp"
#include "state/fragment/multisample_state.hpp"
#include "state/pixels/pixel_state.hpp"
#include "state/select_feedback/select_feedback_state.hpp"
#include "state/core/state_groups.hpp"
#include "state/texture/texture_state.hpp"

namespace softgl::state {

// What the drawable offers, fixed at context creation.
struct ContextConfig {
  int depthBits = 24;   // 0, 16, 24 or 32
  int stencilBits = 8;  // 0 or 8
  int accumBits = 0;    // per channel; 0 = none
  bool doubleBuffer = false;
};

// Dirty bits: a state change marks what the next validate() must rebuild.
enum Dirty : uint32_t {
  kDirtyTransform = 1u << 0,  // matrices, normalize/rescale, clip planes
  kDirtyLighting = 1u << 1,
  kDirtyPrimitive = 1u << 2,  // shade model, cull, polygon mode/offset, point/line
  kDirtyViewport = 1u << 3,
  kDirtyFragment = 1u << 4,  // scissor, depth, masks
  kDirtyFramebuffer = 1u << 5,
  kDirtyTexture = 1u << 6,  // texture objects, bindings, unit enables, env, texgen
  kDirtyAll = 0xFFFFFFFFu,
};

class Context {
 public:
  explicit Context(const ContextConfig& config);
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // --- errors -------------------------------------------------------------
  // GL keeps the first error until glGetError reads it.
  void setError(GLenum e) {
    if (error == GL_NO_ERROR) error = e;
  }
  GLenum error = GL_NO_ERROR;

  // --- state groups --------------------------------------------------------
  ContextConfig config;
  TransformState transform;
  ViewportState viewport;
  CurrentState current;
  LightingState lighting;
  PointState point;
  LineState line;
  PolygonState polygon;
  ScissorState scissor;
  DepthState depth;
  StencilState stencil;
  ColorBufferState colorBuffer;
  AccumState accum;
  HintState hints;
  ArrayState arrays;
  PixelStoreState pixelStore;
  ListState lists;
  std::vector<AttribFrame> attribStack;              // glPushAttrib, at most kMaxAttribStackDepth
  std::vector<ClientAttribFrame> clientAttribStack;  // at most kMaxClientAttribStackDepth
  // Each area below has its own header and owner (see the header comments).
  TextureState texture;
  FragmentOpsState fragmentOps;
  PixelState pixel;
  SelectFeedbackState selectFeedback;
  EvaluatorState evaluators;
  BufferObjectState buffers;
  MultisampleState multisample;

  // --- Begin/End ------------------------------------------------------------
  bool insideBeginEnd = false;
  pipeline::Primitive primitive = pipeline::Primitive::Points;
  pipeline::VertexBatch batch;

  // --- drawing ---------------------------------------------------------------
  // The drawable, set by the platform layer at MakeCurrent. May be null.
  raster::Framebuffer* framebuffer = nullptr;
  // The drawable pixels are read from (glReadPixels, glCopyPixels,
  // glCopyTex*): GLX's read drawable; null: `framebuffer`.
  raster::Framebuffer* readFramebuffer = nullptr;
  bool viewportInitialized = false;  // first MakeCurrent sets viewport/scissor
  // glFlush/glFinish hand finished drawing to the platform layer (GLX shows a
  // single-buffered drawable then). Set by the platform; null: nothing to do.
  void (*onFlush)(Context& ctx, void* owner) = nullptr;
  void* flushOwner = nullptr;
  uint32_t dirty = kDirtyAll;
  pipeline::VertexPlan vertexPlan;  // valid after validate()
  raster::PrimitivePlan primitivePlan;
  raster::FragmentPlan fragmentPlan;
  pipeline::Pipeline pipeline;
  raster::Rasterizer rasterizer;
};

// Rebuilds the plans from the dirty state; called before any drawing.
void validate(Context& ctx);

// The platform layer's MakeCurrent: binds the drawable (may be null) and marks
// the framebuffer dirty. The first non-null bind sets the viewport and the
// scissor box to the drawable's size, as GL specifies for a new context.
void bindFramebuffer(Context& ctx, raster::Framebuffer* fb);
// GLX's glXMakeContextCurrent with a read drawable other than the draw one
// (null: read from the draw framebuffer). Call after bindFramebuffer.
void bindReadFramebuffer(Context& ctx, raster::Framebuffer* fb);
// The framebuffer reads come from (null when nothing is bound).
inline raster::Framebuffer* readFramebufferOf(const Context& ctx) {
  return ctx.readFramebuffer ? ctx.readFramebuffer : ctx.framebuffer;
}

// The calling thread's current context (null if none).
Context* currentContext();
void setCurrentContext(Context* ctx);

}  // namespace softgl::state
