/* Secondary colour with lighting: GL_SEPARATE_SPECULAR_COLOR adds the specular term after
 * the primary colour, GL_COLOR_SUM ignored while lighting; glSecondaryColor has no effect
 * on lit vertices. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

#include <GL/glext.h>

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 48);
  case_lighting_stage();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-3.2, 3.2, -1.6, 1.6, -2, 2);
  glMatrixMode(GL_MODELVIEW);
  static const GLfloat white[4] = {1, 1, 1, 1};
  static const GLfloat half[4] = {0.5f, 0.2f, 0.2f, 1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, half);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glSecondaryColor3f(0, 0, 1);
  glPushMatrix();
  glTranslatef(-1.6f, 0, 0);
  case_sphere(20, 14); /* single colour */
  glPopMatrix();
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glEnable(GL_COLOR_SUM);
  glPushMatrix();
  glTranslatef(1.6f, 0, 0);
  case_sphere(20, 14);
  glPopMatrix();
  log_error("after drawing");
  return case_finish();
}
