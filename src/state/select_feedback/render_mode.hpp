#pragma once
// glRenderMode, glSelectBuffer, glFeedbackBuffer, glPassThrough and the name
// stack (GL 1.5 §5.2, §5.3), and where a batch of primitives goes in each
// render mode.
#include "state/core/context.hpp"

namespace softgl::state {

GLint renderMode(Context& ctx, GLenum mode);
void selectBuffer(Context& ctx, GLsizei size, GLuint* buffer);
void feedbackBuffer(Context& ctx, GLsizei size, GLenum type, GLfloat* buffer);
void passThrough(Context& ctx, float token);

void initNames(Context& ctx);
void loadName(Context& ctx, GLuint name);
void pushName(Context& ctx, GLuint name);
void popName(Context& ctx);

// glEnd's batch: rasterized in GL_RENDER, hit-tested in GL_SELECT, written
// to the feedback buffer in GL_FEEDBACK.
void drawBatch(Context& ctx);

}  // namespace softgl::state
