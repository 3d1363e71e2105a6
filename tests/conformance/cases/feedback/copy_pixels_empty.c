/* glCopyPixels of an empty rectangle in feedback mode: GL 1.5 5.3 has every glCopyPixels with a
 * valid raster position write GL_COPY_PIXEL_TOKEN and the raster position, whatever its size
 * (as glDrawPixels and glBitmap do for empty images). */
#include "feedback_log.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  case_pixel_projection();
  GLfloat buf[64];
  glFeedbackBuffer(64, GL_3D, buf);
  glRenderMode(GL_FEEDBACK);
  glRasterPos2f(4, 5);
  glCopyPixels(0, 0, 0, 4, GL_COLOR);
  glPassThrough(1);
  glCopyPixels(0, 0, 4, 0, GL_COLOR);
  glPassThrough(2);
  glBitmap(0, 0, 0, 0, 1, 1, NULL);
  glPassThrough(3);
  GLint n = glRenderMode(GL_RENDER);
  log_int("values", n);
  log_feedback(n, buf, 3);
  log_error("after feedback");
  return case_finish();
}
