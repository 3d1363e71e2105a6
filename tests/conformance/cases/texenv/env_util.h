/* Helpers of the texture environment cases: one small texture per base format, a row of quads
 * drawing each of them through the current environment, and a logged dump of env state.
 * Quads use the pixel projection and GL_NEAREST, 4 x 4 texels at 4 x 4 pixels each. */
#ifndef SOFTGL_CONFORMANCE_ENV_UTIL_H
#define SOFTGL_CONFORMANCE_ENV_UTIL_H

#include "../texture/tex_util.h"

/* Texels with distinct colours and alphas: each row a hue, each column an alpha. */
static inline void env_texels(GLubyte out[4 * 4 * 4]) {
  static const GLubyte hue[4][3] = {{230, 40, 20}, {30, 200, 60}, {40, 70, 240}, {250, 250, 250}};
  static const GLubyte alpha[4] = {255, 170, 85, 20};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      GLubyte* t = out + 4 * (j * 4 + i);
      memcpy(t, hue[j], 3);
      t[3] = alpha[i];
    }
}

static const GLenum env_formats[6] = {GL_ALPHA,     GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                      GL_INTENSITY, GL_RGB,       GL_RGBA};

/* Six texture objects, one per base format, all from env_texels; names returned in t. */
static inline void env_format_textures(GLuint t[6]) {
  GLubyte img[4 * 4 * 4];
  env_texels(img);
  glGenTextures(6, t);
  for (int f = 0; f < 6; ++f) {
    glBindTexture(GL_TEXTURE_2D, t[f]);
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)env_formats[f], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  }
}

/* A 16 x 16 quad at (x, y) with the current colour and texcoords 0..1. */
static inline void env_quad(float x, float y) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(x, y);
  glTexCoord2f(1, 0);
  glVertex2f(x + 16, y);
  glTexCoord2f(1, 1);
  glVertex2f(x + 16, y + 16);
  glTexCoord2f(0, 1);
  glVertex2f(x, y + 16);
  glEnd();
}

/* The env-mode case: a 96 x 48 window, one column per base format, three rows with different
 * primary colours (translucent orange, opaque blue-grey, half-transparent white). */
static inline int env_mode_case(int argc, char** argv, GLenum mode) {
  case_init(argc, argv, 96, 48);
  tex_stage();
  GLuint t[6];
  env_format_textures(t);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)mode);
  const GLfloat env_colour[4] = {0.2f, 0.9f, 0.5f, 0.6f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
  log_error("after glTexEnv");
  static const GLfloat primary[3][4] = {
      {0.9f, 0.6f, 0.2f, 0.7f}, {0.3f, 0.4f, 0.8f, 1.0f}, {1.0f, 1.0f, 1.0f, 0.5f}};
  glEnable(GL_TEXTURE_2D);
  for (int r = 0; r < 3; ++r)
    for (int f = 0; f < 6; ++f) {
      glBindTexture(GL_TEXTURE_2D, t[f]);
      glColor4fv(primary[r]);
      env_quad(16.0f * (float)f, 16.0f * (float)r);
    }
  log_error("after drawing");
  GLint m;
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &m);
  log_int("GL_TEXTURE_ENV_MODE", m);
  GLfloat c[4];
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  log_floats("GL_TEXTURE_ENV_COLOR", 4, c);
  return case_finish();
}

/* GL_COMBINE with the given RGB and alpha functions on the active unit. */
static inline void env_combine(GLenum rgb_func, GLenum alpha_func) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, (GLint)rgb_func);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, (GLint)alpha_func);
}

static inline void env_rgb_args(GLenum s0, GLenum o0, GLenum s1, GLenum o1, GLenum s2, GLenum o2) {
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, (GLint)s0);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, (GLint)o0);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, (GLint)s1);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, (GLint)o1);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, (GLint)s2);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, (GLint)o2);
}

static inline void env_alpha_args(GLenum s0, GLenum o0, GLenum s1, GLenum o1, GLenum s2,
                                  GLenum o2) {
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, (GLint)s0);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, (GLint)o0);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, (GLint)s1);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, (GLint)o1);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, (GLint)s2);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, (GLint)o2);
}

/* The combine-function case: an RGBA texture of env_texels on a 96 x 48 window; arg0 the
 * texture, arg1 the primary colour, arg2 the constant colour, every operand pair tried in a
 * column: (SRC_COLOR/SRC_ALPHA), (ONE_MINUS_SRC_COLOR, ...), (SRC_ALPHA, ...),
 * (ONE_MINUS_SRC_ALPHA, ...); rows with RGB_SCALE 1, 2 and 4 (ALPHA_SCALE the same). The last
 * two columns swap the sources (primary, constant, texture) with plain operands. */
static inline int env_combine_case(int argc, char** argv, GLenum func) {
  case_init(argc, argv, 96, 48);
  tex_stage();
  GLuint t[6];
  env_format_textures(t);
  glBindTexture(GL_TEXTURE_2D, t[5]);
  glEnable(GL_TEXTURE_2D);
  const GLfloat env_colour[4] = {0.25f, 0.75f, 0.5f, 0.4f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_colour);
  GLenum alpha_func = (func == GL_DOT3_RGB || func == GL_DOT3_RGBA) ? GL_MODULATE : func;
  env_combine(func, alpha_func);
  log_error("after GL_COMBINE_RGB/ALPHA");
  static const GLenum rgb_ops[4] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA,
                                    GL_ONE_MINUS_SRC_ALPHA};
  static const GLenum alpha_ops[4] = {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA,
                                      GL_ONE_MINUS_SRC_ALPHA};
  static const GLfloat scale[3] = {1, 2, 4};
  glColor4f(0.8f, 0.45f, 0.3f, 0.6f);
  for (int r = 0; r < 3; ++r) {
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scale[r]);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, scale[r]);
    for (int c = 0; c < 6; ++c) {
      if (c < 4) {
        GLenum o = rgb_ops[c], a = alpha_ops[c];
        GLenum o1 = rgb_ops[(c + 1) % 4], a1 = alpha_ops[(c + 1) % 4];
        env_rgb_args(GL_TEXTURE, o, GL_PRIMARY_COLOR, o1, GL_CONSTANT, o);
        env_alpha_args(GL_TEXTURE, a, GL_PRIMARY_COLOR, a1, GL_CONSTANT, a);
      } else if (c == 4) {
        env_rgb_args(GL_PRIMARY_COLOR, GL_SRC_COLOR, GL_CONSTANT, GL_SRC_COLOR, GL_TEXTURE,
                     GL_SRC_COLOR);
        env_alpha_args(GL_PRIMARY_COLOR, GL_SRC_ALPHA, GL_CONSTANT, GL_SRC_ALPHA, GL_TEXTURE,
                       GL_SRC_ALPHA);
      } else {
        env_rgb_args(GL_CONSTANT, GL_SRC_COLOR, GL_TEXTURE, GL_ONE_MINUS_SRC_COLOR, GL_PREVIOUS,
                     GL_SRC_ALPHA);
        env_alpha_args(GL_CONSTANT, GL_SRC_ALPHA, GL_TEXTURE, GL_SRC_ALPHA, GL_PREVIOUS,
                       GL_ONE_MINUS_SRC_ALPHA);
      }
      env_quad(16.0f * (float)c, 16.0f * (float)r);
    }
  }
  log_error("after drawing");
  GLint v[3];
  glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &v[0]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, &v[1]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_SOURCE1_RGB, &v[2]);
  log_ints("COMBINE_RGB, COMBINE_ALPHA, SOURCE1_RGB", 3, v);
  GLfloat s[2];
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &s[0]);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &s[1]);
  log_floats("RGB_SCALE, ALPHA_SCALE", 2, s);
  return case_finish();
}

#endif
