// glPushAttrib / glPopAttrib (compiled into display lists).
#include "api/dispatch.hpp"
#include "state/attrib_stack.hpp"

using namespace softgl;

extern "C" {

GLAPI void GLAPIENTRY glPushAttrib(GLbitfield mask) {
  api::listed<state::pushAttrib>(mask);
}
GLAPI void GLAPIENTRY glPopAttrib(void) {
  api::listed<state::popAttrib>();
}

}  // extern "C"
