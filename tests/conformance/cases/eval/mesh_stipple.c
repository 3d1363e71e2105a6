/* glEvalMesh1(GL_LINE) over 20000 grid points is one line strip (GL 1.5 5.1), so the line
 * stipple (factor 2, pattern 0x00FF: 16 fragments on, 16 off, 3.4.2) runs on across the whole
 * strip, however many batches draw it. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 16);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const GLfloat line[2][3] = {{4.25f, 8.5f, 0}, {91.75f, 8.5f, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, &line[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glMapGrid1f(20000, 0, 1);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x00FF);
  glColor3f(1, 1, 1);
  glEvalMesh1(GL_LINE, 0, 20000);
  glMapGrid1f(2, 0, 1); /* the same line as 2 segments */
  glTranslatef(0, 4, 0);
  glEvalMesh1(GL_LINE, 0, 2);
  log_error("after the meshes");
  return case_finish();
}
