/* Feedback tokens of lines: GL_LINE_RESET_TOKEN where the stipple counter restarts (each
 * GL_LINES segment, the first of a strip or loop), GL_LINE_TOKEN elsewhere; a clipped line;
 * glPassThrough markers between them. Twice: stipple off, then on (the counter is reset either
 * way). */
#include "feedback_log.h"

static void lines(void) {
  GLfloat buf[256];
  glFeedbackBuffer(256, GL_2D, buf);
  glRenderMode(GL_FEEDBACK);
  glPassThrough(1.0f);
  glBegin(GL_LINES);
  glVertex2f(1, 1);
  glVertex2f(10, 1);
  glVertex2f(1, 5);
  glVertex2f(10, 5);
  glEnd();
  glPassThrough(2.0f);
  glBegin(GL_LINE_STRIP);
  glVertex2f(2, 2);
  glVertex2f(20, 2);
  glVertex2f(20, 20);
  glEnd();
  glPassThrough(3.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(4, 4);
  glVertex2f(8, 4);
  glVertex2f(8, 8);
  glEnd();
  glPassThrough(4.0f);
  glBegin(GL_LINES); /* clipped at x = 32 */
  glVertex2f(16, 16);
  glVertex2f(48, 24);
  glEnd();
  glPassThrough(5.0f);
  glBegin(GL_LINE_STRIP); /* first segment entirely outside */
  glVertex2f(-20, 10);
  glVertex2f(-10, 10);
  glVertex2f(10, 10);
  glEnd();
  GLint n = glRenderMode(GL_RENDER);
  log_int("glRenderMode(GL_RENDER)", n);
  log_feedback(n, buf, 2);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  case_pixel_projection();
  lines();
  glLineStipple(2, 0x0F0F);
  glEnable(GL_LINE_STIPPLE);
  lines();
  log_error("after feedback");
  return case_finish();
}
