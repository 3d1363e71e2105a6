/* GL_RESCALE_NORMAL under a uniform scale gives the same lighting as unit normals without the
 * scale; GL_NORMALIZE too; neither (left third) shows the scaled normals' brighter light. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

static void sphere_at(float x, float scale) {
  glPushMatrix();
  glTranslatef(x, 0, 0);
  glScalef(scale, scale, scale);
  case_sphere(24, 12);
  glPopMatrix();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 32);
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1.5, 4.5, -1, 1, -2, 2);
  glMatrixMode(GL_MODELVIEW);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  static const GLfloat pos[4] = {0.5f, 0.5f, 1, 0};
  static const GLfloat dif[4] = {0.4f, 0.4f, 0.4f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
  sphere_at(0, 0.45f);
  log_int("GL_RESCALE_NORMAL initially", glIsEnabled(GL_RESCALE_NORMAL));
  glEnable(GL_RESCALE_NORMAL);
  log_error("glEnable(GL_RESCALE_NORMAL)");
  sphere_at(2, 0.45f);
  glDisable(GL_RESCALE_NORMAL);
  glEnable(GL_NORMALIZE);
  sphere_at(4, 0.45f);
  log_int("GL_RESCALE_NORMAL at the end", glIsEnabled(GL_RESCALE_NORMAL));
  return case_finish();
}
