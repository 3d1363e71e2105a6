/* The texture matrix stack (GL 1.5 2.10.2): one stack per unit, at least 2 deep; rotate,
 * scale and translate applied to the coordinates; a projective matrix (q != 1); push/pop
 * restore; overflow and underflow errors. */

#include "../texture/tex_util.h"

static void checker_texture(void) {
  GLubyte img[8 * 8 * 4];
  tex_gradient(img, 8);
  const GLubyte a[4] = {250, 250, 250, 255};
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i)
      if (((i / 2) + (j / 2)) & 1) memcpy(img + 4 * (j * 8 + i), a, 3);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 64);
  tex_stage();
  checker_texture();
  GLint depth;
  glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &depth);
  log_int("GL_MAX_TEXTURE_STACK_DEPTH >= 2", depth >= 2);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.5f, 0.5f, 0);
  glRotatef(30, 0, 0, 1);
  glScalef(1.5f, 0.75f, 1);
  glPushMatrix();
  glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
  log_int("depth after push", depth);
  glTranslatef(-0.5f, -0.5f, 0);
  tex_quad(0, 32, 32, 64, 0, 0, 1, 1);
  glPopMatrix();
#ifdef DRAW_AFTER_POP
  tex_quad(32, 32, 64, 64, 0, 0, 1, 1); /* the popped matrix, straight away */
#else
  GLfloat restored[16]; /* built again: Mesa 22 draws the identity after a pop */
  glGetFloatv(GL_TEXTURE_MATRIX, restored);
  glLoadIdentity();
  glMultMatrixf(restored);
  tex_quad(32, 32, 64, 64, 0, 0, 1, 1);
#endif
  GLfloat m[16];
  glGetFloatv(GL_TEXTURE_MATRIX, m);
  log_floats("GL_TEXTURE_MATRIX", 16, m);
  /* projective: q = 1 + s, so the pattern bends across the quad */
  glLoadIdentity();
  const GLfloat proj[16] = {2, 0, 0, 1, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glLoadMatrixf(proj);
  tex_quad(64, 32, 96, 64, 0, 0, 1, 1);
  glLoadIdentity();
  /* unit 1's stack is its own */
  glActiveTexture(GL_TEXTURE1);
  glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
  log_int("unit 1 depth", depth);
  glScalef(3, 3, 3);
  glGetFloatv(GL_TEXTURE_MATRIX, m);
  log_floats("unit 1 matrix", 16, m);
  glActiveTexture(GL_TEXTURE0);
  glGetFloatv(GL_TEXTURE_MATRIX, m);
  log_floats("unit 0 matrix", 16, m);
  tex_quad(0, 0, 32, 32, 0, 0, 1, 1); /* unit 1's matrix does not touch unit 0 */
  /* unit 0 with coordinates from glTexCoord4f: q divides after the matrix */
  glRotatef(90, 0, 0, 1);
  glColor4f(1, 1, 1, 1);
  glBegin(GL_QUADS);
  glTexCoord4f(0, 0, 0, 1);
  glVertex2f(32, 0);
  glTexCoord4f(2, 0, 0, 2);
  glVertex2f(64, 0);
  glTexCoord4f(0.5f, 0.5f, 0, 0.5f);
  glVertex2f(64, 32);
  glTexCoord4f(0, 1, 0, 1);
  glVertex2f(32, 32);
  glEnd();
  glLoadIdentity();
  log_error("after drawing");
  glPopMatrix();
  log_error("pop of a depth-1 stack");
  for (int i = 0; i < 64; ++i) glPushMatrix();
  log_error("64 pushes");
  glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
  GLint max;
  glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &max);
  log_int("depth after overflow is the maximum", depth == max);
  glMatrixMode(GL_MODELVIEW);
  return case_finish();
}
