/* Material emission only: the sphere glows uniformly, no light contributes. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat em[4] = {0.1f, 0.7f, 0.3f, 1};
  glMaterialfv(GL_FRONT, GL_EMISSION, em);
  case_sphere(24, 12);
  GLfloat got[4];
  glGetMaterialfv(GL_FRONT, GL_EMISSION, got);
  log_floats("GL_EMISSION", 4, got);
  return case_finish();
}
