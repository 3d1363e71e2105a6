/* glWindowPos (GL 1.4): window coordinates directly (no transform, always valid, outside the
 * window too), z clamped and mapped through the depth range, the current colour unlit, the current
 * texture coordinates; each variant once, followed by a bitmap. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

typedef void (*Pos)(void);

static void log_pos(const char* what) {
  GLfloat v[4];
  GLint valid;
  glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
  glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  log_floats(what, 4, v);
  log_int("  valid", valid);
  static const GLubyte dot[2] = {0xC0, 0xC0};
  glBitmap(2, 2, 0, 0, 0, 0, dot);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-5, 5, -5, 5, -5, 5); /* ignored by glWindowPos */
  glDepthRange(0.25, 0.75);
  glColor3f(1, 0.5f, 0);
  glWindowPos2i(1, 1);
  log_pos("2i");
  glWindowPos2s(4, 1);
  log_pos("2s");
  glWindowPos2f(7.5f, 1.5f);
  log_pos("2f");
  glWindowPos2d(10.25, 1.75);
  log_pos("2d");
  const GLint iv[3] = {13, 1, 0};
  glWindowPos3iv(iv);
  log_pos("3iv");
  const GLshort sv[3] = {16, 1, 1};
  glWindowPos3sv(sv);
  log_pos("3sv");
  const GLfloat fv[3] = {19, 1, 0.5f};
  glWindowPos3fv(fv);
  log_pos("3fv");
  const GLdouble dv[3] = {22, 1, 2.0};
  glWindowPos3dv(dv);
  log_pos("3dv (z clamped)");
  glWindowPos3f(25, 1, -1.0f);
  log_pos("3f (z clamped)");
  glWindowPos2f(-10, 40);
  log_pos("outside the window");
  glEnable(GL_LIGHTING);
  glColor3f(0, 1, 1);
  glTexCoord2f(0.25f, 0.5f);
  glWindowPos2i(5, 10);
  log_pos("with lighting on");
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
  log_floats("  colour (not lit)", 4, c);
  glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, c);
  log_floats("  texcoords", 4, c);
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, c);
  log_floats("  distance", 1, c);
  return case_finish();
}
