/* Two-sided lighting: back faces take the back material and the reversed normal
 * (top row: on, bottom row: off, so the clockwise triangle is unlit). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_lighting_stage();

  GLfloat pos[4] = {0, 0, 1, 0}, white[4] = {1, 1, 1, 1}, red[4] = {1, 0.2f, 0.2f, 1};
  GLfloat blue[4] = {0.2f, 0.4f, 1, 1};
  glClearColor(0.3f, 0.3f, 0.3f, 1); /* the unlit triangle shows black on grey */
  glClear(GL_COLOR_BUFFER_BIT);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
  glMaterialfv(GL_BACK, GL_DIFFUSE, blue);
  for (int row = 0; row < 2; ++row) {
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, row == 0);
    float y = row == 0 ? 0.1f : -1.0f;
    glNormal3f(0, 0.6f, 0.8f);
    glBegin(GL_TRIANGLES); /* counter-clockwise: front */
    glVertex2f(-1, y);
    glVertex2f(-0.1f, y);
    glVertex2f(-0.55f, y + 0.9f);
    glEnd();
    glNormal3f(0, 0.6f, -0.8f);
    glBegin(GL_TRIANGLES); /* clockwise: back */
    glVertex2f(0.1f, y);
    glVertex2f(0.55f, y + 0.9f);
    glVertex2f(1, y);
    glEnd();
  }
  GLfloat got[4];
  glGetMaterialfv(GL_BACK, GL_DIFFUSE, got);
  log_floats("GL_BACK GL_DIFFUSE", 4, got);
  return case_finish();
}
