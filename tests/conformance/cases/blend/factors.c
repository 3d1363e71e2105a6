/* Every source factor (columns) against every destination factor (rows), over a
 * destination with colour and alpha, with a blend colour for the CONSTANT_* factors. */
#include "case.h"

static const GLenum kSrc[15] = {GL_ZERO,
                                GL_ONE,
                                GL_SRC_COLOR,
                                GL_ONE_MINUS_SRC_COLOR,
                                GL_DST_COLOR,
                                GL_ONE_MINUS_DST_COLOR,
                                GL_SRC_ALPHA,
                                GL_ONE_MINUS_SRC_ALPHA,
                                GL_DST_ALPHA,
                                GL_ONE_MINUS_DST_ALPHA,
                                GL_CONSTANT_COLOR,
                                GL_ONE_MINUS_CONSTANT_COLOR,
                                GL_CONSTANT_ALPHA,
                                GL_ONE_MINUS_CONSTANT_ALPHA,
                                GL_SRC_ALPHA_SATURATE};

int main(int argc, char** argv) {
  case_init(argc, argv, 120, 112);
  case_pixel_projection();
  glClearColor(0.2f, 0.6f, 0.4f, 0.7f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBlendColor(0.3f, 0.5f, 0.9f, 0.25f);
  glEnable(GL_BLEND);
  for (int s = 0; s < 15; ++s) {
    for (int d = 0; d < 14; ++d) {
      glBlendFunc(kSrc[s], kSrc[d]);
      glColor4f(0.8f, 0.3f, 0.55f, 0.6f);
      glRectf((float)s * 8, (float)d * 8, (float)s * 8 + 8, (float)d * 8 + 8);
    }
  }
  log_error("after the grid");
  GLint v[2];
  glGetIntegerv(GL_BLEND_SRC, &v[0]);
  glGetIntegerv(GL_BLEND_DST, &v[1]);
  log_ints("GL_BLEND_SRC/DST", 2, v);
  GLfloat c[4];
  glGetFloatv(GL_BLEND_COLOR, c);
  log_floats("GL_BLEND_COLOR", 4, c);
  GLubyte px[4];
  glReadPixels(4 * 8 + 3, 6 * 8 + 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_bytes("DST_COLOR x SRC_ALPHA", 4, px);
  glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);
  log_error("glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE)");
  glBlendFunc(GL_RGBA, GL_ONE);
  log_error("glBlendFunc(GL_RGBA, GL_ONE)");
  return case_finish();
}
