/* Textures in display lists (GL 1.5 5.4): glBindTexture, glTexParameter and glTexImage2D
 * are compiled and executed at glCallList; glGenTextures/glDeleteTextures are not compiled.
 * The image is captured at compile time (later changes to client memory do not matter). */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 32);
  tex_stage();
  GLuint t[2];
  glGenTextures(2, t);
  GLubyte img[8 * 8 * 4];
  tex_gradient(img, 8);
  const GLuint list = glGenLists(2);
  glNewList(list, GL_COMPILE);
  glBindTexture(GL_TEXTURE_2D, t[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEndList();
  memset(img, 255, sizeof img);
  glNewList(list + 1, GL_COMPILE);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  glEnable(GL_TEXTURE_2D);
  tex_quad(64, 0, 96, 32, 0, 0, 2, 2);
  glEndList();
  GLint b;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
  log_int("binding after compiling", b);
  glCallList(list);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
  log_int("binding is t[0]", (GLuint)b == t[0]);
  glEnable(GL_TEXTURE_2D);
  tex_quad(0, 0, 32, 32, 0, 0, 1, 1);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  GLubyte red[4 * 4 * 4];
  const GLubyte r[4] = {255, 0, 0, 255}, k[4] = {0, 0, 0, 255};
  tex_checker(red, 4, 2, r, k);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, 0);
  glCallList(list + 1);
  glCallList(list);
  tex_quad(32, 0, 64, 32, 0, 0, 1, 1);
  log_error("after the lists");
  return case_finish();
}
