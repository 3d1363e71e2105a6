/* Global ambient only (GL_LIGHT_MODEL_AMBIENT times the material ambient): a flat disc. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();
  GLfloat amb[4] = {0.6f, 0.4f, 0.9f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  case_sphere(24, 12);
  GLfloat got[4];
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, got);
  log_floats("GL_LIGHT_MODEL_AMBIENT", 4, got);
  return case_finish();
}
