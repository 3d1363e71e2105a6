// Selection and feedback (GL 1.5 §5.2, §5.3). glRenderMode and the buffer
// commands are never compiled; the name stack and glPassThrough are.
#include "api/dispatch.hpp"
#include "state/select_feedback/render_mode.hpp"

using namespace softgl;

extern "C" {

GLAPI GLint GLAPIENTRY glRenderMode(GLenum mode) {
  return api::immediate<state::renderMode>(mode);
}
GLAPI void GLAPIENTRY glSelectBuffer(GLsizei size, GLuint* buffer) {
  api::immediate<state::selectBuffer>(size, buffer);
}
GLAPI void GLAPIENTRY glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  api::immediate<state::feedbackBuffer>(size, type, buffer);
}
GLAPI void GLAPIENTRY glPassThrough(GLfloat token) {
  api::listed<state::passThrough>(token);
}
GLAPI void GLAPIENTRY glInitNames(void) {
  api::listed<state::initNames>();
}
GLAPI void GLAPIENTRY glLoadName(GLuint name) {
  api::listed<state::loadName>(name);
}
GLAPI void GLAPIENTRY glPushName(GLuint name) {
  api::listed<state::pushName>(name);
}
GLAPI void GLAPIENTRY glPopName(void) {
  api::listed<state::popName>();
}

}  // extern "C"
