#include "state/select_feedback/render_mode.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "pipeline/feedback_sink.hpp"
#include "pipeline/select_sink.hpp"
#include "state/select_feedback/pixel_rects.hpp"
#include "state/core/gl_checks.hpp"

namespace softgl::state {

namespace {

// Window z in [0,1] scaled to [0, 2^32 - 1] and rounded (GL 1.5 §5.2).
GLuint scaledDepth(float z) {
  const double s = std::round(std::clamp(double(z), 0.0, 1.0) * 4294967295.0);
  return static_cast<GLuint>(s);
}

void putSelect(SelectFeedbackState& s, GLuint v) {
  if (s.selectCount < s.selectSize) s.selectBuffer[s.selectCount] = v;
  ++s.selectCount;
}

// A hit record: name count, min and max depth, the names bottom first. As
// many values as fit are stored; the rest only count toward the overflow.
void writeHitRecord(SelectFeedbackState& s) {
  putSelect(s, GLuint(s.nameDepth));
  putSelect(s, scaledDepth(s.hit.minZ));
  putSelect(s, scaledDepth(s.hit.maxZ));
  for (int i = 0; i < s.nameDepth; ++i) putSelect(s, s.names[std::size_t(i)]);
  ++s.hits;
  s.hit.reset();
}

void flushHit(SelectFeedbackState& s) {
  if (s.hit.flag) writeHitRecord(s);
}

std::optional<pipeline::FeedbackType> feedbackTypeOf(GLenum type) {
  switch (type) {
    case GL_2D:
      return pipeline::FeedbackType::D2;
    case GL_3D:
      return pipeline::FeedbackType::D3;
    case GL_3D_COLOR:
      return pipeline::FeedbackType::D3Color;
    case GL_3D_COLOR_TEXTURE:
      return pipeline::FeedbackType::D3ColorTexture;
    case GL_4D_COLOR_TEXTURE:
      return pipeline::FeedbackType::D4ColorTexture;
    default:
      return std::nullopt;
  }
}

// The value glRenderMode returns when leaving the current mode.
GLint leaveMode(SelectFeedbackState& s) {
  GLint result = 0;
  if (s.renderMode == GL_SELECT) {
    flushHit(s);
    result = s.selectCount > s.selectSize ? -1 : s.hits;
    s.selectCount = 0;
    s.hits = 0;
    s.nameDepth = 0;
  } else if (s.renderMode == GL_FEEDBACK) {
    result = s.feedback.count > s.feedback.size ? -1 : GLint(s.feedback.count);
    s.feedback.count = 0;
  }
  return result;
}

}  // namespace

// Errors leave the mode unchanged (the command is ignored, §2.5).
GLint renderMode(Context& ctx, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return 0;
  SelectFeedbackState& s = ctx.selectFeedback;
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    ctx.setError(GL_INVALID_ENUM);
    return 0;
  }
  if ((mode == GL_SELECT && !s.selectBufferSet) || (mode == GL_FEEDBACK && !s.feedbackBufferSet)) {
    ctx.setError(GL_INVALID_OPERATION);
    return 0;
  }
  const GLint result = leaveMode(s);
  s.renderMode = mode;
  ctx.dirty |= kDirtyTexture;  // feedback reads unit 0's coordinates (texture/validate_env.cpp)
  if (mode == GL_SELECT) s.hit.reset();
  return result;
}

void selectBuffer(Context& ctx, GLsizei size, GLuint* buffer) {
  if (rejectInsideBeginEnd(ctx)) return;
  SelectFeedbackState& s = ctx.selectFeedback;
  if (size < 0) return ctx.setError(GL_INVALID_VALUE);
  if (s.renderMode == GL_SELECT) return ctx.setError(GL_INVALID_OPERATION);
  s.selectBuffer = buffer;
  s.selectSizeAsGiven = size;
  s.selectSize = buffer ? std::size_t(size) : 0;  // a null array stores nothing
  s.selectBufferSet = true;
  s.selectCount = 0;
}

void feedbackBuffer(Context& ctx, GLsizei size, GLenum type, GLfloat* buffer) {
  if (rejectInsideBeginEnd(ctx)) return;
  SelectFeedbackState& s = ctx.selectFeedback;
  if (s.renderMode == GL_FEEDBACK) return ctx.setError(GL_INVALID_OPERATION);
  const std::optional<pipeline::FeedbackType> t = feedbackTypeOf(type);
  if (!t) return ctx.setError(GL_INVALID_ENUM);
  // A null array cannot hold the values the size promises (as Mesa).
  if (size < 0 || (!buffer && size > 0)) return ctx.setError(GL_INVALID_VALUE);
  s.feedback.data = buffer;
  s.feedback.size = std::size_t(size);
  s.feedback.count = 0;
  s.feedback.type = *t;
  s.feedback.glType = type;
  s.feedbackBufferSet = true;
}

void passThrough(Context& ctx, float token) {
  if (rejectInsideBeginEnd(ctx)) return;
  SelectFeedbackState& s = ctx.selectFeedback;
  if (s.renderMode != GL_FEEDBACK) return;
  s.feedback.put(float(pipeline::kPassThroughToken));
  s.feedback.put(token);
}

// The name stack commands are ignored outside selection mode (as Mesa).
// Any change of the stack first writes the pending hit record.
void initNames(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  SelectFeedbackState& s = ctx.selectFeedback;
  if (s.renderMode != GL_SELECT) return;
  flushHit(s);
  s.nameDepth = 0;
  s.hit.reset();
}

void loadName(Context& ctx, GLuint name) {
  if (rejectInsideBeginEnd(ctx)) return;
  SelectFeedbackState& s = ctx.selectFeedback;
  if (s.renderMode != GL_SELECT) return;
  if (s.nameDepth == 0) return ctx.setError(GL_INVALID_OPERATION);
  flushHit(s);
  s.names[std::size_t(s.nameDepth - 1)] = name;
}

void pushName(Context& ctx, GLuint name) {
  if (rejectInsideBeginEnd(ctx)) return;
  SelectFeedbackState& s = ctx.selectFeedback;
  if (s.renderMode != GL_SELECT) return;
  if (s.nameDepth >= kMaxNameStackDepth) return ctx.setError(GL_STACK_OVERFLOW);
  flushHit(s);
  s.names[std::size_t(s.nameDepth++)] = name;
}

void popName(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  SelectFeedbackState& s = ctx.selectFeedback;
  if (s.renderMode != GL_SELECT) return;
  if (s.nameDepth == 0) return ctx.setError(GL_STACK_UNDERFLOW);
  flushHit(s);
  --s.nameDepth;
}

void drawBatch(Context& ctx) {
  if (ctx.batch.size() == 0) return;
  SelectFeedbackState& s = ctx.selectFeedback;
  switch (s.renderMode) {
    case GL_SELECT: {
      validate(ctx);
      pipeline::SelectSink sink(s.hit);
      ctx.pipeline.drawTo(ctx.vertexPlan, ctx.primitive, ctx.batch, sink);
      break;
    }
    case GL_FEEDBACK: {
      validate(ctx);
      pipeline::FeedbackSink sink(s.feedback, ctx.vertexPlan.flatShade);
      ctx.pipeline.drawTo(ctx.vertexPlan, ctx.primitive, ctx.batch, sink);
      break;
    }
    default:
      if (!ctx.framebuffer) return;
      validate(ctx);
      ctx.pipeline.draw(ctx.vertexPlan, ctx.primitive, ctx.batch, ctx.rasterizer);
      break;
  }
}

void feedbackPixelToken(Context& ctx, GLenum token, const raster::Vertex& rasterPos) {
  SelectFeedbackState& s = ctx.selectFeedback;
  if (s.renderMode != GL_FEEDBACK) return;
  s.feedback.put(float(token));
  pipeline::putFeedbackVertex(s.feedback, rasterPos);
}

void selectRasterPosHit(Context& ctx, float windowZ) {
  SelectFeedbackState& s = ctx.selectFeedback;
  if (s.renderMode == GL_SELECT) s.hit.add(windowZ);
}

}  // namespace softgl::state
