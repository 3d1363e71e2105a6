/* Shininess 0, 5, 30 and 128 on four spheres (GL_NORMALIZE keeps scaled normals unit). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0, 0, 1, 0}, white[4] = {1, 1, 1, 1}, dim[4] = {0.2f, 0.2f, 0.5f, 1};
  static const GLfloat shine[4] = {0, 5, 30, 128};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dim);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glEnable(GL_NORMALIZE);
  for (int i = 0; i < 4; ++i) {
    glLoadIdentity();
    glTranslatef((i & 1) ? 0.6f : -0.6f, (i & 2) ? -0.6f : 0.6f, 0);
    glScalef(0.55f, 0.55f, 0.55f);
    glMaterialf(GL_FRONT, GL_SHININESS, shine[i]);
    case_sphere(24, 12);
  }
  glMaterialf(GL_FRONT, GL_SHININESS, 129);
  log_error("glMaterialf(GL_SHININESS, 129)");
  return case_finish();
}
