/* glPixelMap{fv,uiv,usv} and glGetPixelMapfv/usv: conversions between the integer and float forms
 * of colour maps, the initial maps, sizes, GL_MAX_PIXEL_MAP_TABLE and errors (size 0 or too big,
 * non-power-of-two index-indexed maps, bad map names). Index maps as integers: pixel_map_uint. */
#include "case.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init(argc, argv, 4, 4);
  GLint max;
  glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &max);
  log_int("GL_MAX_PIXEL_MAP_TABLE", max);
  GLfloat f[4];
  glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, f);
  log_floats("initial I_TO_I", 1, f);
  GLint size;
  glGetIntegerv(GL_PIXEL_MAP_S_TO_S_SIZE, &size);
  log_int("initial S_TO_S size", size);
  const GLuint ui[4] = {0, 0x40000000u, 0x80000000u, 0xFFFFFFFFu};
  glPixelMapuiv(GL_PIXEL_MAP_R_TO_R, 4, ui);
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, f);
  log_floats("R_TO_R from uint", 4, f);
  GLushort us[4];
  glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, us);
  log_ints("R_TO_R as ushort", 1, (GLint[]){us[0]});
  log_ints("R_TO_R as ushort 1..3", 3, (GLint[]){us[1], us[2], us[3]});
  const GLfloat cf[3] = {-0.5f, 0.5f, 1.5f};
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 3, cf);
  glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, f);
  log_floats("A_TO_A clamped", 3, f);
  static GLfloat big[512];
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, big);
  log_error("size 0");
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, max + 1, big);
  log_error("size max + 1");
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 3, big);
  log_error("I_TO_G size 3");
  glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 12, big);
  log_error("S_TO_S size 12");
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 7, big);
  log_error("G_TO_G size 7");
  glPixelMapfv(GL_TEXTURE_2D, 4, big);
  log_error("bad map");
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R_SIZE, f);
  log_error("glGetPixelMap of a size name");
  glPixelTransferf(GL_POST_COLOR_MATRIX_RED_SCALE, 1.0f);
  log_error("glPixelTransfer imaging pname");
  glPixelTransferf(GL_TEXTURE_2D, 1.0f);
  log_error("glPixelTransfer bad pname");
  glBegin(GL_POINTS);
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, big);
  glEnd();
  log_error("glPixelMap inside glBegin");
  return case_finish();
}
