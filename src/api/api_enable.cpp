// glEnable / glDisable (the table is in state/core/enables.cpp).
#include "api/dispatch.hpp"
#include "state/core/enables.hpp"

using namespace softgl;

extern "C" {

GLAPI void GLAPIENTRY glEnable(GLenum cap) {
  api::listed<state::setEnabled>(cap, true);
}
GLAPI void GLAPIENTRY glDisable(GLenum cap) {
  api::listed<state::setEnabled>(cap, false);
}

}  // extern "C"
