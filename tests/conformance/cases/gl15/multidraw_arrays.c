/* glMultiDrawArrays from client memory equals one glDrawArrays per entry (a zero count draws
 * nothing), and its errors: a negative primcount or count, a bad mode, inside glBegin/glEnd. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLfloat v[12][2];
  for (int i = 0; i < 12; ++i) {
    v[i][0] = (float)(i % 3) * 20 + (float)(i / 6) * 4 + 2;
    v[i][1] = (float)((i / 3) % 2) * 24 + (float)(i / 6) * 32 + 2;
  }
  static const GLubyte c[12][3] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},     {255, 255, 0},
                                   {0, 255, 255}, {255, 0, 255}, {255, 255, 255}, {128, 0, 0},
                                   {0, 128, 0},   {0, 0, 128},   {128, 128, 0},   {0, 128, 128}};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, c);
  GLint first[3] = {0, 3, 6};
  GLsizei count[3] = {3, 0, 6};
  glMultiDrawArrays(GL_TRIANGLES, first, count, 3);
  log_error("glMultiDrawArrays");
  glMultiDrawArrays(GL_TRIANGLES, first, count, -1);
  log_error("glMultiDrawArrays(primcount -1)");
  GLsizei bad[3] = {3, -1, 3};
  glTranslatef(30, 0, 0);
  glMultiDrawArrays(GL_TRIANGLES, first, bad, 3);
  log_error("glMultiDrawArrays(a count -1)");
  glMultiDrawArrays(GL_DEPTH_TEST, first, count, 3);
  log_error("glMultiDrawArrays(mode GL_DEPTH_TEST)");
  glMultiDrawArrays(GL_TRIANGLES, first, count, 0);
  log_error("glMultiDrawArrays(primcount 0)");
  glBegin(GL_POINTS);
  glMultiDrawArrays(GL_TRIANGLES, first, count, 3);
  glEnd();
  log_error("glMultiDrawArrays inside glBegin/glEnd");
  return case_finish();
}
