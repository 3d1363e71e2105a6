/* glCallLists with glListBase and every index type (bytes, shorts, ints, floats, 2/3/4 bytes). */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint base = glGenLists(8);
  for (GLuint i = 0; i < 8; ++i) {
    glNewList(base + i, GL_COMPILE);
    glColor3f((float)(i & 1), (float)((i >> 1) & 1), (float)((i >> 2) & 1) * 0.5f + 0.5f);
    glRectf(0, 0, 6, 6);
    glTranslatef(7, 0, 0); /* each list moves the pen */
    glEndList();
  }
  glListBase(base);
  GLubyte ub[4] = {0, 1, 2, 3};
  GLshort s[4] = {4, 5, 6, 7};
  GLint in[3] = {1, 3, 5};
  GLfloat f[3] = {6, 2, 0};
  GLubyte two[4] = {0, 7, 0, 2}, three[3] = {0, 0, 4}, four[4] = {0, 0, 0, 6};
  struct {
    GLenum type;
    GLsizei n;
    const void* p;
  } calls[7] = {{GL_UNSIGNED_BYTE, 4, ub}, {GL_SHORT, 4, s},     {GL_INT, 3, in},
                {GL_FLOAT, 3, f},          {GL_2_BYTES, 2, two}, {GL_3_BYTES, 1, three},
                {GL_4_BYTES, 1, four}};
  for (int i = 0; i < 7; ++i) {
    glLoadIdentity();
    glTranslatef(2, 2.0f + (float)i * 9, 0);
    glCallLists(calls[i].n, calls[i].type, calls[i].p);
  }
  GLint lb;
  glGetIntegerv(GL_LIST_BASE, &lb);
  log_int("GL_LIST_BASE is base", lb == (GLint)base);
  glCallLists(1, GL_RGBA, ub);
  log_error("glCallLists(GL_RGBA)");
  return case_finish();
}
