/* glReadPixels with pixel transfer: colour scale/bias and maps, GL_LUMINANCE (R + G + B, clamped)
 * and GL_LUMINANCE_ALPHA of transferred colours, depth scale/bias, stencil shift/offset/map. */
#include "case.h"

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 8, 8, OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 8, 0);
  case_pixel_projection();
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClearDepth(0.25);
  glClearStencil(5);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  GLubyte px[8];
  GLfloat fl[4];
  glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
  log_bytes("luminance (clamped sum)", 1, px);
  glReadPixels(0, 0, 1, 1, GL_LUMINANCE_ALPHA, GL_FLOAT, fl);
  log_floats("luminance alpha float", 2, fl);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_SCALE, 0.25f);
  glPixelTransferf(GL_BLUE_SCALE, 0.0f);
  glPixelTransferf(GL_ALPHA_BIAS, -0.5f);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_bytes("rgba scaled", 4, px);
  glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
  log_bytes("luminance scaled", 1, px);
  glReadPixels(0, 0, 1, 1, GL_LUMINANCE_ALPHA, GL_FLOAT, fl);
  log_floats("luminance alpha scaled", 2, fl);
  glPixelTransferf(GL_RED_SCALE, 4.0f);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, fl);
  log_floats("rgba float clamped", 4, fl);
  GLfloat map[2] = {0.75f, 0.125f};
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, map);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_bytes("rgba mapped", 4, px);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelTransferf(GL_DEPTH_SCALE, 2.0f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.125f);
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, fl);
  log_floats("depth scaled", 1, fl);
  glPixelTransferf(GL_DEPTH_BIAS, 0.75f);
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, (GLushort*)px);
  log_int("depth clamped as ushort", ((GLushort*)px)[0]);
  glPixelTransferi(GL_INDEX_SHIFT, 2);
  glPixelTransferi(GL_INDEX_OFFSET, -1);
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px);
  log_bytes("stencil shifted", 1, px);
  const GLuint smap[32] = {0,  1,  2,  3,   4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15,
                           16, 17, 18, 100, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31};
  glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 32, smap);
  glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, px);
  log_bytes("stencil mapped", 1, px);
  GLushort sv;
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, &sv);
  log_int("stencil mapped ushort", sv);
  log_error("glReadPixels with transfer");
  return case_finish();
}
