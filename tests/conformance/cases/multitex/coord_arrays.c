/* Texture coordinate arrays per unit (GL 1.5 2.8): glClientActiveTexture selects the unit
 * whose array glTexCoordPointer and GL_TEXTURE_COORD_ARRAY refer to; a unit without an array
 * uses its current coordinates. Drawn with glDrawArrays and glDrawElements, logged with the
 * client-state queries and glPushClientAttrib. */

#include "../texture/tex_util.h"

static void unit_texture(int u, const GLubyte* img, int n) {
  glActiveTexture(GL_TEXTURE0 + (GLenum)u);
  glBindTexture(GL_TEXTURE_2D, (GLuint)(u + 1));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 48);
  tex_stage();
  GLubyte img[8 * 8 * 4];
  tex_gradient(img, 8);
  unit_texture(0, img, 8);
  const GLubyte w[4] = {255, 255, 255, 255}, g[4] = {60, 120, 200, 255};
  tex_checker(img, 4, 4, w, g);
  unit_texture(1, img, 4);
  const GLubyte r[4] = {255, 60, 60, 255}, k[4] = {255, 255, 120, 255};
  tex_checker(img, 2, 2, r, k);
  unit_texture(2, img, 2);
  static const GLfloat pos[8] = {0, 0, 48, 0, 48, 48, 0, 48};
  static const GLfloat tc0[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  static const GLshort tc1[12] = {0, 0, 1, 2, 0, 1, 2, 2, 1, 0, 2, 1};
  static const GLdouble tc2[16] = {0, 0, 0, 1, 0.5, 0, 0, 0.5, 1, 1, 0, 1, 0, 0.25, 0, 0.5};
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glEnableClientState(GL_VERTEX_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  glTexCoordPointer(2, GL_FLOAT, 0, tc0);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE1);
  glTexCoordPointer(3, GL_SHORT, 0, tc1);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE2);
  glTexCoordPointer(4, GL_DOUBLE, 0, tc2);
  /* unit 2's array is set but not enabled: its current coordinate applies */
  glMultiTexCoord2f(GL_TEXTURE2, 0.25f, 0.75f);
  glColor4f(1, 1, 1, 1);
  glDrawArrays(GL_QUADS, 0, 4);
  log_error("after glDrawArrays");
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glClientActiveTexture(GL_TEXTURE1);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  GLint v[4];
  glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &v[0]);
  v[1] = glIsEnabled(GL_TEXTURE_COORD_ARRAY);
  glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &v[2]);
  glGetIntegerv(GL_TEXTURE_COORD_ARRAY_TYPE, &v[3]);
  log_ints("client unit, unit 1 array on, size, type", 4, v);
  glPopClientAttrib();
  glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &v[0]);
  v[1] = glIsEnabled(GL_TEXTURE_COORD_ARRAY);
  glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &v[2]);
  glGetIntegerv(GL_TEXTURE_COORD_ARRAY_TYPE, &v[3]);
  log_ints("after pop: client unit, unit 2 array on, size, type", 4, v);
  glClientActiveTexture(GL_TEXTURE1);
  log_int("unit 1 array on after pop", glIsEnabled(GL_TEXTURE_COORD_ARRAY));
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(48, 0, 0);
  static const GLubyte idx[6] = {0, 1, 2, 0, 2, 3};
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
  log_error("after glDrawElements");
  GLint active;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  log_int("server active unit unchanged by client unit", active);
  return case_finish();
}
