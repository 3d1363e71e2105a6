/* Four texture units at once (GL 1.5 3.8.15): each unit its own texture, target, environment,
 * coordinates (glMultiTexCoord), texgen and texture matrix; units apply in order. */

#include "../texture/tex_util.h"

static void make_unit(int u, const GLubyte* img, int n, GLenum env) {
  glActiveTexture(GL_TEXTURE0 + (GLenum)u);
  glBindTexture(GL_TEXTURE_2D, (GLuint)(u + 1));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)env);
  glEnable(GL_TEXTURE_2D);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 64);
  tex_stage();
  GLubyte img[8 * 8 * 4];
  tex_gradient(img, 8);
  make_unit(0, img, 8, GL_MODULATE);
  const GLubyte w[4] = {255, 255, 255, 255}, g[4] = {90, 90, 90, 160};
  tex_checker(img, 4, 2, w, g);
  make_unit(1, img, 4, GL_MODULATE);
  const GLubyte add[4] = {0, 40, 80, 0}, add2[4] = {60, 0, 0, 0};
  tex_checker(img, 2, 2, add, add2);
  make_unit(2, img, 2, GL_ADD);
  glMatrixMode(GL_TEXTURE);
  glRotatef(45, 0, 0, 1);
  glMatrixMode(GL_MODELVIEW);
  const GLubyte o[4] = {255, 128, 0, 255}, p[4] = {128, 0, 255, 255};
  tex_checker(img, 8, 8, o, p);
  make_unit(3, img, 8, GL_BLEND);
  const GLfloat col[4] = {1, 1, 0, 1};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, col);
  /* unit 3 generates its coordinates from object x and y */
  const GLfloat ps[4] = {1.0f / 32, 0, 0, 0}, pt[4] = {0, 1.0f / 48, 0, 0};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_T, GL_OBJECT_PLANE, pt);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  log_error("after setting four units");
  /* left: all four units */
  glColor4f(1, 0.9f, 0.8f, 1);
  glBegin(GL_TRIANGLE_FAN);
  static const float xy[4][2] = {{4, 4}, {60, 8}, {56, 60}, {8, 56}};
  for (int i = 0; i < 4; ++i) {
    float s = (float)(i == 1 || i == 2), t = (float)(i >= 2);
    glMultiTexCoord2f(GL_TEXTURE0, s, t);
    glMultiTexCoord2f(GL_TEXTURE1, 2 * s, 3 * t);
    glMultiTexCoord3f(GL_TEXTURE2, s * 2, t * 2, 0);
    glVertex2fv(xy[i]);
  }
  glEnd();
  /* right: units 1 and 3 disabled, the chain skips them */
  glActiveTexture(GL_TEXTURE1);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE3);
  glDisable(GL_TEXTURE_2D);
  tex_quad(64, 0, 96, 64, 0, 0, 1, 2); /* glTexCoord: unit 0 only; units 1, 2 keep current */
  log_error("after drawing");
  GLfloat cur[4];
  glActiveTexture(GL_TEXTURE2);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur);
  log_floats("unit 2 current coords", 4, cur);
  glActiveTexture(GL_TEXTURE0);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur);
  log_floats("unit 0 current coords", 4, cur);
  return case_finish();
}
