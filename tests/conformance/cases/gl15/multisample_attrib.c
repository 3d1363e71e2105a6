/* GL_MULTISAMPLE_BIT saves the multisample enables and the coverage value and invert flag;
 * GL_ENABLE_BIT saves the enables; glSampleCoverage is compiled into display lists. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

static void log_state(const char* what) {
  GLfloat f;
  GLboolean inv;
  glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &f);
  glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &inv);
  GLint v[5] = {glIsEnabled(GL_MULTISAMPLE), glIsEnabled(GL_SAMPLE_ALPHA_TO_COVERAGE),
                glIsEnabled(GL_SAMPLE_COVERAGE), inv, (GLint)(f * 1000 + 0.5f)};
  log_ints(what, 5, v);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glSampleCoverage(0.25f, GL_TRUE);
  glEnable(GL_SAMPLE_COVERAGE);
  log_state("before push");
  glPushAttrib(GL_MULTISAMPLE_BIT);
  glDisable(GL_MULTISAMPLE);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glDisable(GL_SAMPLE_COVERAGE);
  glSampleCoverage(0.75f, GL_FALSE);
  log_state("changed");
  glPopAttrib();
  log_state("after pop (GL_MULTISAMPLE_BIT)");
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_MULTISAMPLE);
  glSampleCoverage(0.5f, GL_FALSE);
  glPopAttrib();
  log_state("after pop (GL_ENABLE_BIT)");
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glSampleCoverage(0.125f, GL_TRUE);
  glEndList();
  log_state("after compiling");
  glCallList(list);
  log_state("after the list");
  glDeleteLists(list, 1);
  return case_finish();
}
