/* The raster position's valid bit: inside and outside each side of the view volume, w <= 0,
 * user clip planes, and the values an invalid position keeps. Each valid position is marked with
 * a glBitmap dot. */
#include "case.h"

static void probe(const char* what, float x, float y, float z, float w) {
  glRasterPos4f(x, y, z, w);
  GLint valid;
  GLfloat pos[4];
  glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  log_int(what, valid);
  log_floats("  position", 4, pos);
  static const GLubyte dot[2] = {0xC0, 0xC0};
  glBitmap(2, 2, 1, 1, 0, 0, dot);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor3f(1, 1, 0);
  probe("centre", 0, 0, 0, 1);
  probe("inside corner", -0.9f, -0.9f, 0.9f, 1);
  probe("left of", -1.1f, 0, 0, 1);
  probe("right of", 1.1f, 0, 0, 1);
  probe("below", 0, -1.5f, 0, 1);
  probe("above", 0, 2, 0, 1);
  probe("near", 0, 0, -1.01f, 1);
  probe("far", 0, 0, 1.01f, 1);
  probe("on the right edge", 1.0f, 0.5f, 0, 1);
  probe("w = 2", 1.5f, 1.5f, 0, 2);
  probe("w = 0", 0, 0, 0, 0);
  probe("w < 0", 0.5f, 0.5f, 0, -1);
  probe("w < 0 with all negative", -0.5f, -0.5f, -0.5f, -1);
  const GLdouble plane[4] = {1, 0, 0, -0.25};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  probe("user plane keeps", 0.5f, 0.5f, 0, 1);
  probe("user plane clips", 0.0f, 0.5f, 0, 1);
  glDisable(GL_CLIP_PLANE0);
  glColor3f(0, 1, 1);
  glRasterPos2f(3, 3);
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
  log_floats("colour kept by an invalid position", 4, c);
  return case_finish();
}
