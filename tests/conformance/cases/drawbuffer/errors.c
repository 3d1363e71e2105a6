/* glDrawBuffer/glReadBuffer on a single-buffered OSMesa context: FRONT, LEFT,
 * FRONT_AND_BACK and NONE are accepted for drawing; BACK, RIGHT, AUXi are
 * GL_INVALID_OPERATION; bad enums GL_INVALID_ENUM; NONE draws nothing. */
#include "case.h"

static void tryDraw(GLenum mode, const char* what) {
  glDrawBuffer(mode);
  log_error(what);
  GLint v;
  glGetIntegerv(GL_DRAW_BUFFER, &v);
  log_int("  GL_DRAW_BUFFER", v);
}

static void tryRead(GLenum mode, const char* what) {
  glReadBuffer(mode);
  log_error(what);
  GLint v;
  glGetIntegerv(GL_READ_BUFFER, &v);
  log_int("  GL_READ_BUFFER", v);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  GLboolean db;
  glGetBooleanv(GL_DOUBLEBUFFER, &db);
  log_int("GL_DOUBLEBUFFER", db);
  GLint aux;
  glGetIntegerv(GL_AUX_BUFFERS, &aux);
  log_int("GL_AUX_BUFFERS", aux);
  tryDraw(GL_BACK, "glDrawBuffer(GL_BACK)");
  tryDraw(GL_BACK_RIGHT, "glDrawBuffer(GL_BACK_RIGHT)");
  tryDraw(GL_RIGHT, "glDrawBuffer(GL_RIGHT)");
  tryDraw(GL_AUX0, "glDrawBuffer(GL_AUX0)");
  tryDraw(GL_TEXTURE_2D, "glDrawBuffer(GL_TEXTURE_2D)");
  tryDraw(GL_LEFT, "glDrawBuffer(GL_LEFT)");
  tryDraw(GL_FRONT_AND_BACK, "glDrawBuffer(GL_FRONT_AND_BACK)");
  glClearColor(0, 0.5f, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  tryDraw(GL_NONE, "glDrawBuffer(GL_NONE)");
  glColor3f(1, 0, 0);
  glRectf(0, 0, 16, 16); /* not drawn */
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT); /* not cleared */
  tryDraw(GL_FRONT, "glDrawBuffer(GL_FRONT)");
  glColor3f(1, 1, 0);
  glRectf(16, 16, 32, 32);
  tryRead(GL_BACK, "glReadBuffer(GL_BACK)");
  tryRead(GL_FRONT_AND_BACK, "glReadBuffer(GL_FRONT_AND_BACK)");
  tryRead(GL_NONE, "glReadBuffer(GL_NONE)");
  tryRead(GL_LEFT, "glReadBuffer(GL_LEFT)");
  tryRead(GL_FRONT, "glReadBuffer(GL_FRONT)");
  return case_finish();
}
