/* glInterleavedArrays with a buffer bound: the pointer is an offset and every array it sets
 * sources the buffer (GL_T2F_C4UB_V3F, lit GL_C4F_N3F_V3F). */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_unit_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  static const struct {
    GLfloat t[2];
    GLubyte c[4];
    GLfloat v[3];
  } a[3] = {{{0, 0}, {255, 0, 0, 255}, {-1, -1, 0}},
            {{1, 0}, {0, 255, 0, 255}, {0, -1, 0}},
            {{0, 1}, {0, 0, 255, 255}, {-0.5f, 0.9f, 0}}};
  static const GLfloat b[3][10] = {{1, 1, 0, 1, -0.6f, 0, 0.8f, 0.1f, -1, 0},
                                   {0, 1, 1, 1, 0.6f, 0, 0.8f, 1, -1, 0},
                                   {1, 0, 1, 1, 0, 0.6f, 0.8f, 0.55f, 0.9f, 0}};
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, 16 + sizeof a + sizeof b, NULL, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 16, sizeof a, a);
  glBufferSubData(GL_ARRAY_BUFFER, 16 + sizeof a, sizeof b, b);
  glInterleavedArrays(GL_T2F_C4UB_V3F, 0, (const GLvoid*)16);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  GLint bind[3];
  glGetIntegerv(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, &bind[0]);
  glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &bind[1]);
  glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &bind[2]);
  log_int("texcoord, colour, vertex bindings == buf",
          bind[0] == (GLint)buf && bind[1] == (GLint)buf && bind[2] == (GLint)buf);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glInterleavedArrays(GL_C4F_N3F_V3F, 0, (const GLvoid*)(16 + sizeof a));
  glDrawArrays(GL_TRIANGLES, 0, 3);
  log_error("after the draws");
  glDeleteBuffers(1, &buf);
  return case_finish();
}
