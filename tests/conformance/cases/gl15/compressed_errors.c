/* The compressed texture commands reject what is not a specific compressed format (generic
 * compressed formats and uncompressed ones are GL_INVALID_ENUM for them), bad targets, and calls
 * inside glBegin/glEnd; a sub-image cannot match the (uncompressed) image it would modify. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  static const GLubyte data[64] = {0};
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 64, data);
  log_error("glCompressedTexImage2D(GL_RGBA)");
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 4, 4, 0, 8, data);
  log_error("glCompressedTexImage2D(GL_COMPRESSED_RGB, generic)");
  glCompressedTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 0, 64, data);
  log_error("glCompressedTexImage2D(target GL_TEXTURE_3D)");
  glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGBA, 4, 0, 16, data);
  log_error("glCompressedTexImage1D(GL_COMPRESSED_RGBA)");
  glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_LUMINANCE, 4, 4, 1, 0, 16, data);
  log_error("glCompressedTexImage3D(GL_LUMINANCE)");
  glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, 64, data);
  log_error("glCompressedTexSubImage2D(GL_RGBA)");
  glCompressedTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 4, 4, GL_RGBA, 64, data);
  log_error("glCompressedTexSubImage2D(target GL_TEXTURE_1D)");
  glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, GL_COMPRESSED_RGB, 8, data);
  log_error("glCompressedTexSubImage1D(GL_COMPRESSED_RGB)");
  glCompressedTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 4, 4, 1, GL_RGB, 8, data);
  log_error("glCompressedTexSubImage3D(GL_RGB)");
  glBegin(GL_POINTS);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 64, data);
  glEnd();
  log_error("glCompressedTexImage2D inside glBegin/glEnd");
  GLubyte out[64];
  glGetCompressedTexImage(GL_TEXTURE_2D, -1, out);
  log_error("glGetCompressedTexImage(level -1)");
  glGetCompressedTexImage(GL_DEPTH_TEST, 0, out);
  log_error("glGetCompressedTexImage(target GL_DEPTH_TEST)");
  GLint hint;
  glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST);
  glGetIntegerv(GL_TEXTURE_COMPRESSION_HINT, &hint);
  log_int("GL_TEXTURE_COMPRESSION_HINT is GL_NICEST", hint == GL_NICEST);
  return case_finish();
}
