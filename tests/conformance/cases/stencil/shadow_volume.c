/* Stencil with depth: a depth-fail (z-fail) count of two overlapping boxes' faces over a
 * floor, then the floor darkened where the count is non-zero. */
#include "case.h"

static void quad(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, z);
  glVertex3f(x1, y0, z);
  glVertex3f(x1, y1, z);
  glVertex3f(x0, y1, z);
  glEnd();
}

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 64, 64, OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 8, 0);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.8f, 0.8f, 0.6f);
  quad(0, 0, 64, 64, 0); /* the floor at depth 0.5 */
  glColor3f(0.9f, 0.2f, 0.2f);
  quad(40, 40, 60, 60, 0.5f); /* an occluder in front */
  glEnable(GL_STENCIL_TEST);
  glDepthMask(GL_FALSE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  /* back faces behind the floor: incr on zfail; front faces: decr on zfail */
  glStencilOp(GL_KEEP, GL_INCR_WRAP, GL_KEEP);
  quad(8, 8, 40, 40, -0.6f);
  quad(24, 24, 56, 56, -0.6f);
  glStencilOp(GL_KEEP, GL_DECR_WRAP, GL_KEEP);
  quad(8, 8, 40, 40, -0.4f);
  quad(24, 24, 56, 56, 0.4f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glStencilFunc(GL_NOTEQUAL, 0, 0xFF);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ZERO, GL_SRC_COLOR);
  glColor3f(0.4f, 0.4f, 0.5f);
  quad(0, 0, 64, 64, 0);
  GLubyte s[3];
  glReadPixels(12, 12, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[0]);
  glReadPixels(30, 30, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[1]);
  glReadPixels(50, 50, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[2]);
  log_bytes("stencil at (12,12) (30,30) (50,50)", 3, s);
  return case_finish();
}
