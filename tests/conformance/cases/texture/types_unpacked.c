/* Unpacked unsigned component types on upload (GL 1.5 3.6.4, table 3.5): UNSIGNED_SHORT,
 * UNSIGNED_INT and FLOAT sources of RGBA, and RED, GREEN, BLUE, ALPHA, BGR, LUMINANCE and
 * LUMINANCE_ALPHA formats of UNSIGNED_BYTE; drawn in cells and read back. (The signed types
 * are texture/types_signed.) */
#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 48);
  tex_stage();
  GLubyte src[4 * 4 * 4 * 4];
  for (int k = 0; k < (int)sizeof src; ++k) src[k] = (GLubyte)(k * 67 + 19);
  /* floats in [-0.1, 1.1] chosen so that no value times 255 lies on a half */
  GLfloat fsrc[4 * 4 * 4];
  for (int k = 0; k < 64; ++k) fsrc[k] = (float)((k * 7) % 13) / 10.8f - 0.1f;
  const GLenum fmt[10] = {GL_RGBA, GL_RGBA,  GL_RGBA, GL_RED,       GL_GREEN,
                          GL_BLUE, GL_ALPHA, GL_BGR,  GL_LUMINANCE, GL_LUMINANCE_ALPHA};
  const GLenum type[10] = {GL_UNSIGNED_SHORT, GL_UNSIGNED_INT,  GL_FLOAT,         GL_UNSIGNED_BYTE,
                           GL_UNSIGNED_BYTE,  GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE, GL_UNSIGNED_BYTE,
                           GL_UNSIGNED_BYTE,  GL_UNSIGNED_BYTE};
  glEnable(GL_TEXTURE_2D);
  for (int k = 0; k < 10; ++k)
    tex_upload_cell(k, fmt[k], type[k], type[k] == GL_FLOAT ? (const void*)fsrc : (const void*)src);
  return case_finish();
}
