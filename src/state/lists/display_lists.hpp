#pragma once
// Display lists (GL 1.5 §5.4): compiling, calling and naming lists. The
// recording of ordinary commands is api::listed (src/api/dispatch.hpp); this
// file owns the list commands' own semantics and errors.
#include <span>
#include <vector>

#include "state/core/context.hpp"

namespace softgl::state {

void newList(Context& ctx, GLuint list, GLenum mode);
void endList(Context& ctx);

// Executes list `list` (undefined lists are ignored), at most
// kMaxListNesting levels deep; deeper calls are ignored.
void callList(Context& ctx, GLuint list);

// glCallLists after its names were decoded: `offsets` are the values of the
// caller's array; each executes list base + offset with the base current at
// execution time. `error` is GL_NO_ERROR or the error the arguments carried
// (raised when the command executes, so a compiled glCallLists raises it when
// its list is called).
void callListOffsets(Context& ctx, GLenum error, std::span<const GLuint> offsets);

// Decodes glCallLists' array into `offsets`. Returns the error the arguments
// carry (INVALID_ENUM for a bad type, then INVALID_VALUE for n < 0), or
// GL_NO_ERROR.
GLenum decodeListNames(GLsizei n, GLenum type, const void* lists, std::vector<GLuint>& offsets);

void listBase(Context& ctx, GLuint base);
GLuint genLists(Context& ctx, GLsizei range);
void deleteLists(Context& ctx, GLuint list, GLsizei range);
GLboolean isList(Context& ctx, GLuint list);

}  // namespace softgl::state
