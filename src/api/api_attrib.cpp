// glPushAttrib / glPopAttrib (compiled into display lists) and
// glPushClientAttrib / glPopClientAttrib (client state: never compiled).
#include "api/dispatch.hpp"
#include "state/attrib/server_stack.hpp"
#include "state/attrib/client_stack.hpp"

using namespace softgl;

extern "C" {

GLAPI void GLAPIENTRY glPushAttrib(GLbitfield mask) {
  api::listed<state::pushAttrib>(mask);
}
GLAPI void GLAPIENTRY glPopAttrib(void) {
  api::listed<state::popAttrib>();
}
GLAPI void GLAPIENTRY glPushClientAttrib(GLbitfield mask) {
  api::immediate<state::pushClientAttrib>(mask);
}
GLAPI void GLAPIENTRY glPopClientAttrib(void) {
  api::immediate<state::popClientAttrib>();
}

}  // extern "C"
