/* glBlendFuncSeparate: different RGB and alpha factors; alpha read back. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  glColor4f(1, 0, 0, 0.25f);
  glRectf(4, 4, 30, 60);
  glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
  glColor4f(0, 0.25f, 0.5f, 0.75f);
  glRectf(34, 4, 60, 60);
  log_error("after drawing");
  GLint v[4];
  glGetIntegerv(GL_BLEND_SRC_RGB, &v[0]);
  glGetIntegerv(GL_BLEND_DST_RGB, &v[1]);
  glGetIntegerv(GL_BLEND_SRC_ALPHA, &v[2]);
  glGetIntegerv(GL_BLEND_DST_ALPHA, &v[3]);
  log_ints("GL_BLEND_SRC_RGB/DST_RGB/SRC_ALPHA/DST_ALPHA", 4, v);
  GLubyte px[8];
  glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glReadPixels(40, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px + 4);
  log_bytes("left, right", 8, px);
  glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_FOG);
  log_error("glBlendFuncSeparate(.., GL_FOG)");
  return case_finish();
}
