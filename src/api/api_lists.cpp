// Display-list entry points (GL 1.5 §5.4). List management is never compiled;
// glCallList and glCallLists are.
#include <vector>

#include "api/dispatch.hpp"
#include "state/lists/display_lists.hpp"

using namespace softgl;

extern "C" {

GLAPI void APIENTRY glNewList(GLuint list, GLenum mode) {
  api::immediate<state::newList>(list, mode);
}

GLAPI void APIENTRY glEndList(void) {
  api::immediate<state::endList>();
}

GLAPI void APIENTRY glCallList(GLuint list) {
  api::listed<state::callList>(list);
}

GLAPI void APIENTRY glCallLists(GLsizei n, GLenum type, const void* lists) {
  state::Context* ctx = state::currentContext();
  if (!ctx) return;
  if (ctx->lists.compiling) {
    // The names are read now; the base is applied when the list executes.
    std::vector<GLuint> offsets;
    const GLenum error = state::decodeListNames(n, type, lists, offsets);
    ctx->lists.pending.commands.emplace_back(
        [error, names = std::move(offsets)](state::Context& c) {
          state::callListOffsets(c, error, names);
        });
    if (ctx->lists.compileMode != GL_COMPILE_AND_EXECUTE) return;
    const auto& recorded = ctx->lists.pending.commands.back();
    recorded(*ctx);
    return;
  }
  // Immediate calls reuse one buffer per thread: text drawn with glCallLists
  // allocates nothing per string. Lists executed here never come back to
  // this entry point, so the buffer is not re-entered.
  thread_local std::vector<GLuint> scratch;
  const GLenum error = state::decodeListNames(n, type, lists, scratch);
  state::callListOffsets(*ctx, error, scratch);
}

GLAPI void APIENTRY glListBase(GLuint base) {
  api::listed<state::listBase>(base);
}

GLAPI GLuint APIENTRY glGenLists(GLsizei range) {
  return api::immediate<state::genLists>(range);
}

GLAPI void APIENTRY glDeleteLists(GLuint list, GLsizei range) {
  api::immediate<state::deleteLists>(list, range);
}

GLAPI GLboolean APIENTRY glIsList(GLuint list) {
  return api::immediate<state::isList>(list);
}

}  // extern "C"
