/* Point parameter defaults and GL_POINT_BIT push/pop of them. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

static void logState(const char* what) {
  GLfloat v[6];
  glGetFloatv(GL_POINT_SIZE_MIN, v);
  glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, v + 1);
  glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v + 2);
  glGetFloatv(GL_POINT_SIZE, v + 5);
  log_str("state", what);
  log_floats("  MIN, FADE, ATTENUATION, SIZE", 6, v);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  logState("defaults");
  glPushAttrib(GL_POINT_BIT);
  glPointParameterf(GL_POINT_SIZE_MIN, 3);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 2);
  static const GLfloat atten[3] = {1, 2, 3};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, atten);
  glPointSize(5);
  logState("changed");
  glPopAttrib();
  logState("popped");
  return case_finish();
}
