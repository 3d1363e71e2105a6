#pragma once
// Immediate-mode vertex input (GL 1.5 §2.6-2.7): glBegin/glEnd and the
// current attributes. Vertex arrays and display lists feed vertices through
// these same functions, so all paths share one set of semantics.
#include "state/core/context.hpp"

namespace softgl::state {

struct CompiledRun;

void begin(Context& ctx, GLenum mode);
void end(Context& ctx);
void vertex(Context& ctx, float x, float y, float z, float w);  // glVertex*
void color(Context& ctx, float r, float g, float b, float a);   // glColor* (already normalized)
void normal(Context& ctx, float x, float y, float z);           // glNormal*
void secondaryColor(Context& ctx, float r, float g, float b);   // glSecondaryColor3* (normalized)
void fogCoord(Context& ctx, float c);                           // glFogCoord*
void texCoord(Context& ctx, int unit, float s, float t, float r,
              float q);  // glTexCoord*/glMultiTexCoord*
void multiTexCoord(Context& ctx, GLenum target, float s, float t, float r, float q);
void edgeFlag(Context& ctx, bool flag);
void index(Context& ctx, float c);  // glIndex*: stored (GL_CURRENT_INDEX); contexts are RGBA
void rect(Context& ctx, float x1, float y1, float x2, float y2);  // glRect*

// A display list's glBegin ... glEnd compiled into arrays (state/lists/compiled_run.hpp),
// replayed with what its closures would do: the same batches, drawn at the same vertices, and
// the same current attributes after. Returns false, having done nothing, where the closures
// must run instead (between glBegin and glEnd, where the run's glBegin is an error).
bool replayRun(Context& ctx, const CompiledRun& run);

}  // namespace softgl::state
