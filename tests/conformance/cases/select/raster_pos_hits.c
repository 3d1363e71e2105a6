/* Selection and the raster position (GL 1.5 5.2): a valid glRasterPos or glWindowPos is a hit
 * at its window z, an invalid glRasterPos is not; glBitmap, glDrawPixels, glCopyPixels and
 * glClear add no hit and change no pixel while selecting. */
#define GL_GLEXT_PROTOTYPES
#include "select_log.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection(); /* window z = (1 - z) / 2 */
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  static GLubyte img[8 * 8 * 4];
  for (int i = 0; i < (int)sizeof img; ++i) img[i] = 0xFF;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLuint buf[64];
  glSelectBuffer(64, buf);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  glRasterPos3f(4, 4, 0.5f);  /* window z 0.25 */
  glRasterPos3f(8, 8, -0.5f); /* 0.75 */
  glBitmap(8, 8, 0, 0, 1, 1, img);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glCopyPixels(0, 0, 8, 8, GL_COLOR);
  glLoadName(2);
  glRasterPos2f(40, 4); /* outside the view volume: invalid, no hit */
  glBitmap(8, 8, 0, 0, 1, 1, img);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glLoadName(3);
  glWindowPos3f(40, 4, 0.5f); /* always valid, even outside the window */
  glLoadName(4);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glPushName(5);
  glRasterPos3f(16, 16, 0.0f); /* 0.5 */
  glRasterPos3f(16, 16, 0.0f);
  GLint hits = glRenderMode(GL_RENDER);
  log_records("hits", hits, buf, 64);
  GLint valid;
  glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  log_int("GL_CURRENT_RASTER_POSITION_VALID", valid);
  GLfloat depth;
  glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  log_float("depth after the selected glClear", depth);
  log_error("after selection");
  return case_finish();
}
