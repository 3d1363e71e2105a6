/* Feedback of the pixel commands (GL 1.5 5.3): glDrawPixels, glCopyPixels and glBitmap write
 * GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN and GL_BITMAP_TOKEN followed by the current raster
 * position (window x, y, z, clip w, raster colour, raster texture coordinates), only while the
 * raster position is valid; glBitmap still moves it, and nothing is drawn. */
#define GL_GLEXT_PROTOTYPES
#include "feedback_log.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  glClearColor(0.2f, 0.2f, 0.2f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  static GLubyte img[16 * 16 * 4];
  for (int i = 0; i < (int)sizeof img; ++i) img[i] = 0xFF;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLfloat buf[256];
  glFeedbackBuffer(256, GL_4D_COLOR_TEXTURE, buf);
  glRenderMode(GL_FEEDBACK);
  glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
  glTexCoord4f(0.5f, 2.0f, -1.0f, 2.0f);
  glRasterPos3f(0.5f, -0.25f, -2.0f); /* clip w 2 */
  glColor3f(1, 0, 0);                 /* after glRasterPos: not fed back */
  glPassThrough(1);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPassThrough(2);
  glCopyPixels(0, 0, 8, 8, GL_COLOR);
  glPassThrough(3);
  glBitmap(16, 16, 0, 0, 4, -2, img);
  glBitmap(16, 16, 0, 0, 4, -2, img); /* the raster position moved */
  glPassThrough(4);
  glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, img); /* an empty image has its token too */
  glPassThrough(5);
  glWindowPos3f(3, 4, 0.25f); /* clip w 1, the current colour */
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPassThrough(6);
  glRasterPos3f(50, 0, -2); /* outside the view volume: invalid, no tokens */
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glCopyPixels(0, 0, 8, 8, GL_COLOR);
  glBitmap(16, 16, 0, 0, 4, -2, img);
  glPassThrough(7);
  GLint n = glRenderMode(GL_RENDER);
  log_int("values", n);
  log_feedback(n, buf, 12);
  log_error("after feedback");
  return case_finish();
}
