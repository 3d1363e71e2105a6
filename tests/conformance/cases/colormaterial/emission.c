/* glColorMaterial(GL_FRONT, GL_EMISSION): glColor sets the material's emission;
 * the sphere's colour changes from stack to stack. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();
  glEnable(GL_NORMALIZE);
  GLfloat pos[4] = {0.6f, 0.8f, 1, 0}, amb[4] = {0.3f, 0.3f, 0.3f, 1},
          dif[4] = {0.7f, 0.7f, 0.7f, 1};
  GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
  glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glColorMaterial(GL_FRONT, GL_EMISSION);
  glEnable(GL_COLOR_MATERIAL);
  for (int i = 0; i < 4; ++i) {
    glColor3f(i == 1 ? 0.2f : 1.0f, (float)i / 3.0f, i == 3 ? 1.0f : 0.2f);
    glPushMatrix();
    glTranslatef(-0.9f + 0.6f * (float)i, 0, 0);
    glScalef(0.3f, 1, 0.3f);
    case_sphere(16, 12);
    glPopMatrix();
  }
  GLfloat got[4];
  glGetMaterialfv(GL_FRONT, GL_EMISSION, got);
  log_floats("material GL_EMISSION after the last glColor", 4, got);
  GLint v;
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &v);
  log_int("GL_COLOR_MATERIAL_PARAMETER", v);
  return case_finish();
}
