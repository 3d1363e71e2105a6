/* glGetPixelMapuiv: an index map (GL_PIXEL_MAP_S_TO_S) returns its integers (GL 1.5 6.1.3), a
 * colour map returns c (2^32 - 1) rounded to nearest (0.5 gives 2^31). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 4, 4);
  GLfloat f[4];
  GLuint back[2];
  const GLushort sus[2] = {3, 65535};
  glPixelMapusv(GL_PIXEL_MAP_S_TO_S, 2, sus);
  glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S, back);
  log_ints("S_TO_S as uint", 2, (GLint[]){(GLint)back[0], (GLint)back[1]});
  glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, f);
  log_floats("S_TO_S as float", 2, f);
  const GLfloat cf[3] = {-0.5f, 0.5f, 1.5f};
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 3, cf);
  glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, f);
  log_floats("A_TO_A clamped", 3, f);
  glGetPixelMapuiv(GL_PIXEL_MAP_A_TO_A, back);
  log_ints("A_TO_A as uint", 2, (GLint[]){(GLint)back[0], (GLint)back[1]});
  return case_finish();
}
