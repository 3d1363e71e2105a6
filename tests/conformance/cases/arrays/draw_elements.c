/* glDrawElements with unsigned byte, short and int indices into one vertex array. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLfloat v[10][2];
  for (int i = 0; i < 10; ++i) {
    v[i][0] = (float)(i % 5) * 15.0f + 2;
    v[i][1] = (float)(i / 5) * 16.0f + 4;
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  static const GLubyte ub[6] = {0, 1, 5, 1, 6, 5};
  static const GLushort us[6] = {2, 3, 7, 3, 8, 7};
  static const GLuint ui[3] = {3, 4, 9};
  glColor3f(1, 0, 0);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, ub);
  glColor3f(0, 1, 0);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, us);
  glColor3f(0, 0, 1);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, ui);
  glTranslatef(0, 32, 0);
  glColor3f(1, 1, 0);
  glDrawElements(GL_LINE_LOOP, 6, GL_UNSIGNED_BYTE, ub);
  glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, ub);
  log_error("glDrawElements(GL_FLOAT indices)");
  return case_finish();
}
