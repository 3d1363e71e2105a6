#include "glu/gl_emitter.hpp"

namespace softgl::glu {

void GlEmitter::begin(GLenum mode) {
  glBegin(mode);
}
void GlEmitter::end() {
  glEnd();
}
void GlEmitter::normal(float x, float y, float z) {
  glNormal3f(x, y, z);
}
void GlEmitter::texCoord(float s, float t) {
  glTexCoord2f(s, t);
}
void GlEmitter::vertex(float x, float y, float z) {
  glVertex3f(x, y, z);
}

}  // namespace softgl::glu
