/* glTexParameter / glGetTexParameter errors and values (GL 1.5 3.8.4, 6.1.3): bad target,
 * pname and enum values; negative levels; the initial state of table 6.19. */

#include "tex_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  const GLenum pn[] = {GL_TEXTURE_MIN_FILTER,   GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S,
                       GL_TEXTURE_WRAP_T,       GL_TEXTURE_WRAP_R,     GL_TEXTURE_BASE_LEVEL,
                       GL_TEXTURE_MAX_LEVEL,    GL_GENERATE_MIPMAP,    GL_TEXTURE_COMPARE_MODE,
                       GL_TEXTURE_COMPARE_FUNC, GL_DEPTH_TEXTURE_MODE, GL_TEXTURE_RESIDENT};
  GLint v[12];
  for (int i = 0; i < 12; ++i) glGetTexParameteriv(GL_TEXTURE_2D, pn[i], &v[i]);
  log_ints("initial integer parameters", 12, v);
  GLfloat f[3];
  glGetTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_MIN_LOD, &f[0]);
  glGetTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_MAX_LOD, &f[1]);
  glGetTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_PRIORITY, &f[2]);
  log_floats("initial MIN_LOD MAX_LOD PRIORITY", 3, f);
  log_error("after the queries");
  glTexParameteri(GL_TEXTURE_2D + 1, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  log_error("bad target");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WIDTH, 4);
  log_error("bad pname");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  log_error("mipmap mag filter");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR);
  log_error("wrap GL_LINEAR");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
  log_error("base level -1");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1);
  log_error("max level -1");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_ADD);
  log_error("compare func GL_ADD");
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGB);
  log_error("depth mode GL_RGB");
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WIDTH, v);
  log_error("get bad pname");
  glGetTexParameteriv(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, v);
  log_error("get proxy target");
  const GLint bc[4] = {0x7fffffff, 0, 0x3fffffff, 0x7fffffff};
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
  GLfloat got[4];
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, got);
  log_floats("border colour from integers", 4, got);
  const GLfloat bf[4] = {2.0f, -1.0f, 0.25f, 0.5f};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bf);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, got);
  log_floats("border colour clamped", 4, got);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 1.5f);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, got);
  log_float("priority 1.5 clamped", got[0]);
  return case_finish();
}
