/* glGetTexImage returns each base format as GL 1.5 table 6.1 says (L -> (L,0,0,1),
 * I -> (I,0,0,1), A -> (0,0,0,A)), in several formats and types and a mipmap level. */
#include <stdio.h>

#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  const GLubyte src[2 * 2 * 4] = {10, 20,  30,  40,  50,  60,  70,  80,
                                  90, 100, 110, 120, 130, 140, 150, 160};
  static const GLenum kBase[] = {GL_ALPHA,     GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                 GL_INTENSITY, GL_RGB,       GL_RGBA};
  for (int k = 0; k < 6; ++k) {
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)kBase[k], 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
    GLubyte rgba[16];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    char name[48];
    snprintf(name, sizeof name, "base 0x%04x as RGBA", (unsigned)kBase[k]);
    log_bytes(name, 16, rgba);
    GLubyte lum[8];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, lum);
    snprintf(name, sizeof name, "base 0x%04x as LUMINANCE_ALPHA", (unsigned)kBase[k]);
    log_bytes(name, 8, lum);
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
  GLfloat f[16];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, f);
  log_floats("RGBA as FLOAT", 16, f);
  GLushort p[4];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p);
  GLint pi[4] = {p[0], p[1], p[2], p[3]};
  log_ints("RGB as 5_6_5", 4, pi);
  GLubyte bgra[16];
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
  log_bytes("as BGRA", 16, bgra);
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, src + 8);
  GLubyte l1[4];
  glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, l1);
  log_bytes("level 1", 4, l1);
  glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, l1);
  log_error("proxy target");
  glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, l1);
  log_error("level -1");
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, p);
  log_error("RGBA with 5_6_5");
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
  log_error("depth of a colour texture");
  return case_finish();
}
