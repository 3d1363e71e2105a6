/* Antialiased polygons drawn front to back with GL_SRC_ALPHA_SATURATE, GL_ONE over a black,
 * alpha-0 buffer (the GL 1.5 3.5.6 method): a quad strip and a fan whose interior edges must
 * not show, and a second fan behind them. */
#include <math.h>

#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
  glColor3f(1, 0.8f, 0.2f);
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= 6; ++i) {
    glVertex2f(4.3f + 8.9f * (float)i, 4.2f + 1.3f * (float)i);
    glVertex2f(4.7f + 8.9f * (float)i, 18.6f + 0.7f * (float)i);
  }
  glEnd();
  glColor3f(0.2f, 0.9f, 1);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(32.2f, 42.4f);
  for (int i = 0; i <= 9; ++i) {
    const double a = 6.2831853 * i / 9.0;
    glVertex2f(32.2f + 17.3f * (float)cos(a), 42.4f + 17.3f * (float)sin(a));
  }
  glEnd();
  glColor3f(1, 0.2f, 0.5f); /* behind: fills only what is left */
  glBegin(GL_POLYGON);
  glVertex2f(10.5f, 30.0f);
  glVertex2f(54.5f, 30.0f);
  glVertex2f(54.5f, 61.0f);
  glVertex2f(10.5f, 61.0f);
  glEnd();
  log_error("after drawing");
  return case_finish();
}
