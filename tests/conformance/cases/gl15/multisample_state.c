/* Multisample state on a single-sample buffer: the enables and glSampleCoverage are kept and
 * queried but, with GL_SAMPLE_BUFFERS 0, change nothing that is drawn (GL 1.5 §3.2.1, §4.1.3). */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

static void draw(void) {
  glBegin(GL_TRIANGLES);
  glColor4f(1, 0, 0, 0.25f);
  glVertex2f(2, 2);
  glColor4f(0, 1, 0, 0.5f);
  glVertex2f(30, 2);
  glColor4f(0, 0, 1, 0.75f);
  glVertex2f(16, 60);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLint i;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &i);
  log_int("GL_SAMPLE_BUFFERS", i);
  glGetIntegerv(GL_SAMPLES, &i);
  log_int("GL_SAMPLES", i);
  log_int("GL_MULTISAMPLE", glIsEnabled(GL_MULTISAMPLE));
  log_int("GL_SAMPLE_ALPHA_TO_COVERAGE", glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE));
  log_int("GL_SAMPLE_ALPHA_TO_ONE", glIsEnabled(GL_SAMPLE_ALPHA_TO_ONE));
  log_int("GL_SAMPLE_COVERAGE", glIsEnabled(GL_SAMPLE_COVERAGE));
  GLfloat f;
  GLboolean b;
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &f);
  glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &b);
  log_float("GL_SAMPLE_COVERAGE_VALUE", f);
  log_int("GL_SAMPLE_COVERAGE_INVERT", b);
  draw();
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glEnable(GL_SAMPLE_ALPHA_TO_ONE);
  glEnable(GL_SAMPLE_COVERAGE);
  glSampleCoverage(0.3f, GL_TRUE);
  log_error("enables and glSampleCoverage");
  glTranslatef(32, 0, 0);
  draw();
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &f);
  glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &b);
  log_float("GL_SAMPLE_COVERAGE_VALUE", f);
  log_int("GL_SAMPLE_COVERAGE_INVERT", b);
  glSampleCoverage(2.5f, GL_FALSE);
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &f);
  log_float("glSampleCoverage(2.5) clamps to", f);
  glSampleCoverage(-1, GL_FALSE);
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &f);
  log_float("glSampleCoverage(-1) clamps to", f);
  glDisable(GL_MULTISAMPLE);
  log_int("GL_MULTISAMPLE after glDisable", glIsEnabled(GL_MULTISAMPLE));
  glBegin(GL_POINTS);
  glSampleCoverage(0.5f, GL_FALSE);
  glEnd();
  log_error("glSampleCoverage inside glBegin/glEnd");
  return case_finish();
}
