/* glDrawPixels and glBitmap in display lists: the image and the unpack state are taken at compile
 * time; glPixelTransfer, glPixelMap and glPixelZoom are compiled too (executed only by glCallList);
 * glReadPixels is not. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 16);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte img[8 * 8 * 3];
  for (int i = 0; i < 64; ++i)
    img[3 * i] = (GLubyte)(i * 4), img[3 * i + 1] = 128, img[3 * i + 2] = (GLubyte)(255 - i * 4);
  GLubyte bits[8] = {0xFF, 0x81, 0x81, 0x99, 0x99, 0x81, 0x81, 0xFF};
  GLfloat map[2] = {1.0f, 0.0f};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1); /* not compiled: executes now */
  glRasterPos2i(0, 0);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE, img);
  glPixelZoom(2, 1);
  glRasterPos2i(8, 0);
  glDrawPixels(4, 4, GL_RGB, GL_UNSIGNED_BYTE, img);
  glPixelZoom(1, 1);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, map);
  glPixelTransferf(GL_BLUE_SCALE, 0.25f);
  glRasterPos2i(0, 8);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE, img);
  glPixelTransferf(GL_BLUE_SCALE, 1.0f);
  glColor3f(1, 1, 0);
  glRasterPos2i(20, 4);
  glBitmap(8, 8, 0, 0, 9, 0, bits);
  glBitmap(8, 8, 0, 0, 9, 0, bits);
  glEndList();
  log_error("compile");
  for (int i = 0; i < 64 * 3; ++i) img[i] = 0;
  for (int i = 0; i < 8; ++i) bits[i] = 0;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  GLint size;
  glGetIntegerv(GL_PIXEL_MAP_B_TO_B_SIZE, &size);
  log_int("GL_PIXEL_MAP_B_TO_B_SIZE after compile", size);
  glCallList(list);
  log_error("glCallList");
  GLfloat rp[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
  log_floats("raster position after the list", 4, rp);
  return case_finish();
}
