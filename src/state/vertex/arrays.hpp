#pragma once
// Vertex arrays (GL 1.5 §2.8): the client array state and the array draws.
// Every element is fed through state/vertex/immediate_input.hpp, so arrays, display
// lists and immediate mode share one set of vertex semantics.
#include <array>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "state/core/context.hpp"

namespace softgl::state {

void vertexPointer(Context& ctx, GLint size, GLenum type, GLsizei stride, const void* pointer);
void normalPointer(Context& ctx, GLenum type, GLsizei stride, const void* pointer);
void colorPointer(Context& ctx, GLint size, GLenum type, GLsizei stride, const void* pointer);
void secondaryColorPointer(Context& ctx, GLint size, GLenum type, GLsizei stride,
                           const void* pointer);
void fogCoordPointer(Context& ctx, GLenum type, GLsizei stride, const void* pointer);
void texCoordPointer(Context& ctx, GLint size, GLenum type, GLsizei stride, const void* pointer);
void edgeFlagPointer(Context& ctx, GLsizei stride, const void* pointer);
void indexPointer(Context& ctx, GLenum type, GLsizei stride, const void* pointer);
void enableClientState(Context& ctx, GLenum array);
void disableClientState(Context& ctx, GLenum array);
void clientActiveTexture(Context& ctx, GLenum texture);
void interleavedArrays(Context& ctx, GLenum format, GLsizei stride, const void* pointer);
void getPointerv(Context& ctx, GLenum pname, void** params);

// The array glEnableClientState(array) names (texture coordinates: the
// client active unit's), or null if array is not one.
ArrayPointer* clientArray(Context& ctx, GLenum array);

// The array draws, executed now.
void arrayElement(Context& ctx, GLint i);
void drawArrays(Context& ctx, GLenum mode, GLint first, GLsizei count);
void drawElements(Context& ctx, GLenum mode, GLsizei count, GLenum type, const void* indices);
void drawRangeElements(Context& ctx, GLenum mode, GLuint start, GLuint end, GLsizei count,
                       GLenum type, const void* indices);
// GL 1.4 §2.8: one draw per i < primcount, after checking every count.
void multiDrawArrays(Context& ctx, GLenum mode, const GLint* first, const GLsizei* count,
                     GLsizei primcount);
void multiDrawElements(Context& ctx, GLenum mode, const GLsizei* count, GLenum type,
                       const void* const* indices, GLsizei primcount);

// The same draws compiled into the list under construction: the enabled
// arrays are read now (GL 1.5 §5.4), and errors are raised when the list
// executes.
void recordArrayElement(Context& ctx, GLint i);
void recordDrawArrays(Context& ctx, GLenum mode, GLint first, GLsizei count);
void recordDrawElements(Context& ctx, GLenum mode, GLsizei count, GLenum type, const void* indices);
void recordDrawRangeElements(Context& ctx, GLenum mode, GLuint start, GLuint end, GLsizei count,
                             GLenum type, const void* indices);
void recordMultiDrawArrays(Context& ctx, GLenum mode, const GLint* first, const GLsizei* count,
                           GLsizei primcount);
void recordMultiDrawElements(Context& ctx, GLenum mode, const GLsizei* count, GLenum type,
                             const void* const* indices, GLsizei primcount);

}  // namespace softgl::state
