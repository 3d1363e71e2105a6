// glHint, glFlush, glFinish. Flush and Finish are never compiled into display
// lists (GL 1.5 §5.4).
#include "api/dispatch.hpp"
#include "state/core/hint_flush_finish.hpp"

using namespace softgl;

extern "C" {

GLAPI void GLAPIENTRY glHint(GLenum target, GLenum mode) {
  api::listed<state::hint>(target, mode);
}
GLAPI void GLAPIENTRY glFlush(void) {
  api::immediate<state::flush>();
}
GLAPI void GLAPIENTRY glFinish(void) {
  api::immediate<state::finish>();
}

}  // extern "C"
