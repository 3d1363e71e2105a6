/* GL_MAP_COLOR on glDrawPixels: RGBA components through the GL_PIXEL_MAP_R_TO_R .. A_TO_A tables
 * (sizes 2, 5, 16 and 256) after scale and bias; glGetPixelMap returns them. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 16);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLfloat r[2] = {1.0f, 0.0f};
  GLfloat g[5] = {0.0f, 0.9f, 0.1f, 0.8f, 0.2f};
  GLfloat b[16];
  for (int i = 0; i < 16; ++i) b[i] = (float)((i * 5) % 16) / 15.0f;
  GLfloat a[256];
  for (int i = 0; i < 256; ++i) a[i] = 1.0f;
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, r);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 5, g);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 16, b);
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 256, a);
  log_error("glPixelMapfv");
  static GLubyte img[32 * 16 * 4], img2[32 * 16 * 4];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      GLubyte* p = &img[(y * 32 + x) * 4];
      p[0] = (GLubyte)(x * 8), p[1] = (GLubyte)(y * 16), p[2] = (GLubyte)(x * 4 + y * 8), p[3] = 0;
      for (int c = 0; c < 4; ++c) img2[(y * 32 + x) * 4 + c] = p[c];
    }
  glRasterPos2i(0, 0);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img); /* maps off */
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelTransferf(GL_GREEN_SCALE, 0.5f);
  glRasterPos2i(16, 0);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 32);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 16);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img2);
  log_error("glDrawPixels with maps");
  GLint sizes[4];
  glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, &sizes[0]);
  glGetIntegerv(GL_PIXEL_MAP_G_TO_G_SIZE, &sizes[1]);
  glGetIntegerv(GL_PIXEL_MAP_B_TO_B_SIZE, &sizes[2]);
  glGetIntegerv(GL_PIXEL_MAP_A_TO_A_SIZE, &sizes[3]);
  log_ints("map sizes", 4, sizes);
  GLfloat back[5];
  glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, back);
  log_floats("G_TO_G", 5, back);
  GLint mapColor;
  glGetIntegerv(GL_MAP_COLOR, &mapColor);
  log_int("GL_MAP_COLOR", mapColor);
  return case_finish();
}
