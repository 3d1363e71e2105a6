/* The raster position's texture coordinates (GL 1.5 2.13) come from each unit's current
 * coordinates through that unit's texgen and texture matrix, whether or not the unit has a
 * texture enabled: units 0-3 with different texgen modes and matrices, textures off, then
 * unit 2 textured with a sphere map. */
#include <GL/gl.h>
#include <GL/glext.h>

#include "case.h"

static void log_units(const char* what) {
  for (int u = 0; u < 4; ++u) {
    glActiveTexture(GL_TEXTURE0 + (GLenum)u);
    GLfloat c[4];
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, c);
    log_floats(what, 4, c);
  }
  glActiveTexture(GL_TEXTURE0);
}

static void normal_map_unit3(void) {
  glActiveTexture(GL_TEXTURE3);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);
  glActiveTexture(GL_TEXTURE2);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.25f, -0.5f, 0.125f);
  glRotatef(30, 0, 0, 1);
  for (int u = 0; u < 4; ++u)
    glMultiTexCoord4f(GL_TEXTURE0 + (GLenum)u, 0.1f * (float)(u + 1), 0.2f, 0.3f, 1.0f);
  glNormal3f(0.0f, 0.6f, 0.8f);
  /* unit 0: texture matrix only */
  glActiveTexture(GL_TEXTURE0);
  glMatrixMode(GL_TEXTURE);
  glScalef(2, 3, 4);
  glTranslatef(0.5f, 0, 0);
  /* unit 1: OBJECT_LINEAR S and EYE_LINEAR T */
  glActiveTexture(GL_TEXTURE1);
  const GLfloat ps[4] = {1, 2, 0, 0.5f}, pt[4] = {0, 1, 1, 0};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glMatrixMode(GL_MODELVIEW);
  glTexGenfv(GL_T, GL_EYE_PLANE, pt);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  /* unit 2: a rotation (SPHERE_MAP S and T from the second position on) */
  glActiveTexture(GL_TEXTURE2);
  glMatrixMode(GL_TEXTURE);
  glRotatef(90, 0, 0, 1);
  /* unit 3: Q projective through the matrix (NORMAL_MAP S, T, R from the second position) */
  glActiveTexture(GL_TEXTURE3);
  const GLfloat proj[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1};
  glLoadMatrixf(proj);
  glMatrixMode(GL_MODELVIEW);
  glActiveTexture(GL_TEXTURE0);
  log_error("after setting the units");
#ifdef TEXGEN_UNTEXTURED
  glActiveTexture(GL_TEXTURE2);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  normal_map_unit3();
  glActiveTexture(GL_TEXTURE0);
#endif
  glRasterPos3f(0.2f, 0.1f, -0.3f);
  log_units("raster texcoords, no texture");
  /* unit 2 textured with SPHERE_MAP: the others keep their texgen and matrices too */
  glActiveTexture(GL_TEXTURE2);
#ifndef TEXGEN_UNTEXTURED
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  normal_map_unit3();
#endif
  const GLubyte texel[4] = {255, 255, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glRasterPos4f(-0.3f, 0.4f, 0.2f, 2.0f);
  log_units("raster texcoords, unit 2 textured");
  /* in a display list, executed later */
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glRasterPos2f(0.5f, 0.5f);
  glEndList();
  glMultiTexCoord4f(GL_TEXTURE1, 9, 9, 9, 1);
  glCallList(list);
  log_units("raster texcoords from the list");
  log_error("at the end");
  return case_finish();
}
