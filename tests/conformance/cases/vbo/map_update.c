/* glMapBuffer / glUnmapBuffer: vertices written through the mapping are drawn after the unmap;
 * the mapping's state is queried while mapped and after. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  GLuint buf;
  glGenBuffers(1, &buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, 8 * sizeof(GLfloat), NULL, GL_STREAM_DRAW);
  GLfloat* p = (GLfloat*)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
  log_error("glMapBuffer(GL_WRITE_ONLY)");
  log_int("pointer is not null", p != NULL);
  GLint mapped, access;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &mapped);
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &access);
  log_int("GL_BUFFER_MAPPED while mapped", mapped);
  log_int("GL_BUFFER_ACCESS is GL_WRITE_ONLY", access == GL_WRITE_ONLY);
  GLvoid* q = NULL;
  glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q);
  log_int("GL_BUFFER_MAP_POINTER == mapped pointer", q == (GLvoid*)p);
  if (p) {
    static const GLfloat quad[] = {8, 8, 56, 8, 56, 40, 8, 40};
    for (int i = 0; i < 8; ++i) p[i] = quad[i];
  }
  log_int("glUnmapBuffer", glUnmapBuffer(GL_ARRAY_BUFFER));
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &mapped);
  log_int("GL_BUFFER_MAPPED after unmap", mapped);
  glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q);
  log_int("GL_BUFFER_MAP_POINTER after unmap is null", q == NULL);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  glColor3f(0.2f, 0.8f, 0.4f);
  glDrawArrays(GL_QUADS, 0, 4);
  /* Map again read-write and move the quad up. */
  p = (GLfloat*)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
  if (p)
    for (int i = 1; i < 8; i += 2) p[i] += 16;
  glUnmapBuffer(GL_ARRAY_BUFFER);
  glColor3f(0.9f, 0.1f, 0.1f);
  glDrawArrays(GL_LINE_LOOP, 0, 4);
  log_error("after the draws");
  glDeleteBuffers(1, &buf);
  return case_finish();
}
