/* Proxy targets (GL 1.5 3.8.1): a supported size records its state, an unsupported one
 * zeroes it without an error; proxies reject no valid image and define no texels. */

#include "tex_util.h"

static void query(GLenum target, const char* name) {
  GLint v[3];
  glGetTexLevelParameteriv(target, 0, GL_TEXTURE_WIDTH, &v[0]);
  glGetTexLevelParameteriv(target, 0, GL_TEXTURE_HEIGHT, &v[1]);
  glGetTexLevelParameteriv(target, 0, GL_TEXTURE_INTERNAL_FORMAT, &v[2]);
  log_ints(name, 3, v);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 256, 128, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  log_error("proxy 256x128");
  query(GL_PROXY_TEXTURE_2D, "proxy 2D 256x128");
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 1 << 20, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  log_error("proxy 2^20 x 64");
  query(GL_PROXY_TEXTURE_2D, "proxy 2D too wide");
  glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_LUMINANCE, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  query(GL_PROXY_TEXTURE_1D, "proxy 1D 64");
  glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGB, 16, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  query(GL_PROXY_TEXTURE_3D, "proxy 3D 16^3");
  glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGB, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  query(GL_PROXY_TEXTURE_CUBE_MAP, "proxy cube 32");
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 3, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  log_error("proxy non-power-of-two");
  /* The real target is untouched. */
  query(GL_TEXTURE_2D, "GL_TEXTURE_2D");
  GLubyte b[4];
  glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, b);
  log_error("glGetTexImage of a proxy");
  glBindTexture(GL_PROXY_TEXTURE_2D, 1);
  log_error("glBindTexture of a proxy");
  return case_finish();
}
