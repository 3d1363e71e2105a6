/* The raster distance (GL 1.5 2.13): the eye distance of the raster position, or with
 * GL_FOG_COORDINATE_SOURCE = GL_FOG_COORDINATE the current fog coordinate (0 for glWindowPos
 * otherwise); pixel rectangles are fogged with it, also under GL_FOG_HINT GL_FASTEST. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

static GLubyte white[8 * 8 * 4];

static void draw_at(float x, float y, const char* what) {
  glRasterPos3f(x, y, -2.0f); /* eye distance sqrt(x^2 + y^2 + 4) */
  GLfloat d;
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
  log_float(what, d);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, white);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 48, 32);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  for (int i = 0; i < (int)sizeof white; ++i) white[i] = 0xFF;
  glMatrixMode(GL_PROJECTION);
  glOrtho(-3, 3, -2, 2, 0, 10);
  glMatrixMode(GL_MODELVIEW);
  static const GLfloat fogColor[4] = {0, 0, 1, 1};
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, fogColor);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0);
  glFogf(GL_FOG_END, 8);
  glFogCoordf(6.0f);
  draw_at(-2.5f, 1.0f, "depth source: eye distance");
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
  draw_at(-1.0f, 1.0f, "fog coordinate source: glFogCoordf(6)");
  glFogCoordf(2.0f);
  GLfloat d;
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
  log_float("latched at glRasterPos, not at glFogCoord", d);
  glHint(GL_FOG_HINT, GL_FASTEST);
  draw_at(0.5f, 1.0f, "GL_FASTEST, glFogCoordf(2)");
  glHint(GL_FOG_HINT, GL_DONT_CARE);
  glWindowPos2i(36, 20);
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
  log_float("glWindowPos, fog coordinate source", d);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, white);
  glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
  glWindowPos2i(36, 4);
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
  log_float("glWindowPos, depth source", d);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, white);
  log_error("after the draws");
  return case_finish();
}
