/* Point size distance attenuation (GL 1.4): a row of points receding in perspective with
 * GL_POINT_DISTANCE_ATTENUATION (0, 0.5, 0.05), clamped by GL_POINT_SIZE_MIN/MAX. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 64);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -0.5, 0.5, 1, 40);
  glMatrixMode(GL_MODELVIEW);
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat atten[3] = {0, 0.5f, 0.05f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
  glPointParameterf(GL_POINT_SIZE_MIN, 2);
  glPointParameterf(GL_POINT_SIZE_MAX, 14);
  glPointSize(16);
  glBegin(GL_POINTS);
  for (int i = 0; i < 10; ++i) {
    glColor3f(1, 0.1f * (float)i, 0.2f);
    glVertex3f(-1.2f + 0.5f * (float)i, 0, -1.5f - 3.0f * (float)i);
  }
  glEnd();
  GLfloat v[3];
  glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v);
  log_floats("GL_POINT_DISTANCE_ATTENUATION", 3, v);
  glGetFloatv(GL_POINT_SIZE_MIN, v);
  glGetFloatv(GL_POINT_SIZE_MAX, v + 1);
  glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, v + 2);
  log_floats("GL_POINT_SIZE_MIN/MAX/FADE_THRESHOLD_SIZE", 3, v);
  glPointParameterf(GL_POINT_SIZE_MIN, -1);
  log_error("glPointParameterf(GL_POINT_SIZE_MIN, -1)");
  glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1);
  log_error("glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1)");
  glPointParameteri(GL_POINT_FADE_THRESHOLD_SIZE, 3);
  glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, v);
  log_float("GL_POINT_FADE_THRESHOLD_SIZE after 3", v[0]);
  glPointParameterf(GL_FOG, 1);
  log_error("glPointParameterf(GL_FOG)");
  return case_finish();
}
