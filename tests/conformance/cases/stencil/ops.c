/* Every stencil operation as the fail, zfail and zpass op (rows), the stencil values read
 * back, and a visualisation pass with GL_EQUAL per value. */
#include "case.h"

static const GLenum kOps[8] = {GL_KEEP, GL_ZERO,   GL_REPLACE,   GL_INCR,
                               GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 128, 48, OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 8, 0);
  case_pixel_projection();
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  /* column i starts at stencil value 0 (i even), 255 (i % 4 == 1) or 7 */
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  for (int i = 0; i < 8; ++i) {
    glStencilFunc(GL_ALWAYS, (i % 4 == 1) ? 255 : (i % 2 ? 7 : 0), 0xFF);
    glRectf((float)i * 16, 0, (float)i * 16 + 16, 48);
  }
  /* a far quad in depth for the zfail row */
  glEnable(GL_DEPTH_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glBegin(GL_QUADS);
  glVertex3f(0, 16, -0.5f); /* depth 0.25... nearer than 0.5 */
  glVertex3f(128, 16, -0.5f);
  glVertex3f(128, 32, -0.5f);
  glVertex3f(0, 32, -0.5f);
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_EQUAL, 3, 0x0); /* mask 0: always equal; ref 3 used by REPLACE */
  for (int i = 0; i < 8; ++i) {
    const float x = (float)i * 16 + 4;
    /* row 0 (y 0-16): the fail op, with a function that never passes */
    glStencilFunc(GL_NEVER, 3, 0xFF);
    glStencilOp(kOps[i], GL_KEEP, GL_KEEP);
    glRectf(x, 2, x + 8, 14);
    /* row 1 (y 16-32): zfail, behind the depth quad */
    glStencilFunc(GL_ALWAYS, 3, 0xFF);
    glStencilOp(GL_KEEP, kOps[i], GL_KEEP);
    glRectf(x, 18, x + 8, 30);
    /* row 2 (y 32-48): zpass */
    glStencilOp(GL_KEEP, GL_KEEP, kOps[i]);
    glRectf(x, 34, x + 8, 46);
  }
  log_error("after the ops");
  GLubyte s[8 * 3];
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < 8; ++i)
      glReadPixels(i * 16 + 8, r * 16 + 8, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s[r * 8 + i]);
  log_bytes("fail row", 8, s);
  log_bytes("zfail row", 8, s + 8);
  log_bytes("zpass row", 8, s + 16);
  /* show the stencil values as grey levels */
  glDisable(GL_DEPTH_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  static const int shown[] = {0, 1, 2, 3, 4, 6, 7, 8, 248, 252, 254, 255};
  for (unsigned k = 0; k < sizeof shown / sizeof shown[0]; ++k) {
    glStencilFunc(GL_EQUAL, shown[k], 0xFF);
    const float g = (float)(k + 1) / 12.0f;
    glColor3f(g, 1 - g, (k % 2) ? 1.0f : 0.0f);
    glRectf(0, 0, 128, 48);
  }
  GLint v[3];
  glGetIntegerv(GL_STENCIL_FAIL, &v[0]);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &v[1]);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &v[2]);
  log_ints("GL_STENCIL_FAIL/PASS_DEPTH_FAIL/PASS_DEPTH_PASS", 3, v);
  glStencilOp(GL_KEEP, GL_ONE, GL_KEEP);
  log_error("glStencilOp(.., GL_ONE, ..)");
  return case_finish();
}
