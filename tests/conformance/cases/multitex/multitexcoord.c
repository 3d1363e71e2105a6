/* glMultiTexCoord{1,2,3,4}{s,i,f,d}[v] set one unit's current coordinates (missing ones 0, 0,
 * 1); glTexCoord sets unit 0; the queries follow glActiveTexture (GL 1.5 2.7). In a display
 * list, the coordinates are replayed. */

#include "../texture/tex_util.h"

static void dump(void) {
  for (int u = 0; u < 4; ++u) {
    glActiveTexture(GL_TEXTURE0 + (GLenum)u);
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c);
    log_floats("current coords", 4, c);
  }
  glActiveTexture(GL_TEXTURE0);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  dump();
  glMultiTexCoord1s(GL_TEXTURE1, 3);
  glMultiTexCoord2i(GL_TEXTURE2, -4, 5);
  glMultiTexCoord3f(GL_TEXTURE3, 0.5f, 0.25f, 0.125f);
  glTexCoord4d(7, 8, 9, 10);
  dump();
  const GLshort sv[4] = {1, 2, 3, 4};
  const GLint iv[3] = {-1, -2, -3};
  const GLfloat fv[2] = {0.75f, -0.75f};
  const GLdouble dv[1] = {42.5};
  glMultiTexCoord4sv(GL_TEXTURE0, sv);
  glMultiTexCoord3iv(GL_TEXTURE1, iv);
  glMultiTexCoord2fv(GL_TEXTURE2, fv);
  glMultiTexCoord1dv(GL_TEXTURE3, dv);
  dump();
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMultiTexCoord4f(GL_TEXTURE2, 9, 8, 7, 6);
  glEndList();
  glActiveTexture(GL_TEXTURE2);
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c);
  log_floats("unit 2 after compile", 4, c);
  glCallList(list);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c);
  log_floats("unit 2 after call", 4, c);
  glPushAttrib(GL_CURRENT_BIT);
  glMultiTexCoord2f(GL_TEXTURE2, 0, 0);
  glPopAttrib();
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c);
  log_floats("unit 2 after CURRENT_BIT pop", 4, c);
  log_error("at the end");
  return case_finish();
}
