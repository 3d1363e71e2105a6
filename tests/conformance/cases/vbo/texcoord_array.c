/* Texture coordinates from an array buffer (shorts and doubles), read back through the current
 * texture coordinates that glArrayElement sets, for two texture units. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  static const GLshort ts[] = {1, 2, 3, 4, 5, 6, 7, 8, -9, 10, 11, 12};
  static const GLdouble td[] = {0.25, 0.5, 0.75, 1.5, 2.5, 3.5};
  GLuint buf[2];
  glGenBuffers(2, buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof ts, ts, GL_STATIC_DRAW);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(4, GL_SHORT, 0, 0);
  glBindBuffer(GL_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ARRAY_BUFFER, sizeof td, td, GL_STATIC_DRAW);
  glClientActiveTexture(GL_TEXTURE1);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glTexCoordPointer(3, GL_DOUBLE, 0, 0);
  GLint b;
  glGetIntegerv(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, &b);
  log_int("unit 1 GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING == buf[1]", b == (GLint)buf[1]);
  glClientActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, &b);
  log_int("unit 0 GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING == buf[0]", b == (GLint)buf[0]);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  GLfloat t[4];
  glBegin(GL_POINTS);
  glArrayElement(1);
  glEnd();
  glActiveTexture(GL_TEXTURE0);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  log_floats("unit 0 after element 1", 4, t);
  glActiveTexture(GL_TEXTURE1);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  log_floats("unit 1 after element 1", 4, t);
  glBegin(GL_POINTS);
  glArrayElement(0);
  glEnd();
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  log_floats("unit 1 after element 0", 4, t);
  glActiveTexture(GL_TEXTURE0);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
  log_floats("unit 0 after element 0", 4, t);
  log_error("after the elements");
  glDeleteBuffers(2, buf);
  return case_finish();
}
