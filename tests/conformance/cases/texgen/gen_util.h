/* Helpers of the texgen cases: an 8 x 8 checker texture on GL_TEXTURE_2D, plane setting for
 * one coordinate, and the lit-free sphere/grid stage. */
#ifndef SOFTGL_CONFORMANCE_GEN_UTIL_H
#define SOFTGL_CONFORMANCE_GEN_UTIL_H

#include "../texture/tex_util.h"

/* An 8 x 8 RGBA checker of 4 x 4 cells with a gradient folded in, nearest, repeating: cells
 * show where the coordinates land, the gradient which way they run. */
static inline void gen_texture(void) {
  GLubyte img[8 * 8 * 4];
  tex_gradient(img, 8);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i)
      if (((i / 2) + (j / 2)) & 1) img[4 * (j * 8 + i) + 2] = 255;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
}

/* Sets coordinate `coord` (GL_S..GL_Q) to `mode`, with plane p for the linear modes, and
 * enables it. */
static inline void gen_coord(GLenum coord, GLenum mode, const GLfloat p[4]) {
  glTexGeni(coord, GL_TEXTURE_GEN_MODE, (GLint)mode);
  if (mode == GL_OBJECT_LINEAR) glTexGenfv(coord, GL_OBJECT_PLANE, p);
  if (mode == GL_EYE_LINEAR) glTexGenfv(coord, GL_EYE_PLANE, p);
  glEnable(GL_TEXTURE_GEN_S + (coord - GL_S));
}

/* Clears to dark grey with depth, unit projection, depth test on. */
static inline void gen_stage(void) {
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  case_unit_projection();
  glEnable(GL_DEPTH_TEST);
}

/* A sphere of radius 0.5 at (x, y) in the unit view, rotated a little so poles are off-axis. */
static inline void gen_sphere_at(float x, float y) {
  glPushMatrix();
  glTranslatef(x, y, 0);
  glRotatef(25, 1, 0.3f, 0);
  glScalef(0.55f, 0.55f, 0.55f);
  case_sphere(24, 16);
  glPopMatrix();
}

/* Two half-size grids in the top half of the unit view, the right one rotated by 30 degrees. */
static inline void gen_grids(void) {
  for (int i = 0; i < 2; ++i) {
    glPushMatrix();
    glTranslatef(i ? 0.6f : -0.6f, 0.6f, 0);
    glRotatef(i ? 30.0f : 0.0f, 0, 0, 1);
    glScalef(0.5f, 0.5f, 0.5f);
    case_grid(4);
    glPopMatrix();
  }
}

/* The texture matrix of the active unit: load m (column-major). */
static inline void gen_texture_matrix(const GLfloat m[16]) {
  glMatrixMode(GL_TEXTURE);
  glLoadMatrixf(m);
  glMatrixMode(GL_MODELVIEW);
}

/* Moves coordinate `from` (0..3 = s..q) into s and `from2` into t, q stays q. */
static inline void gen_select_coords(int from, int from2) {
  GLfloat m[16] = {0};
  m[4 * from + 0] = 1;
  m[4 * from2 + 1] = 1;
  m[15] = 1;
  gen_texture_matrix(m);
}

/* The sphere-map style case: `mode` on S, T and R, four spheres: (S,T), (T,R), (R,S) through
 * the texture matrix, and (S,T) with a spinning modelview. Logs the current-state queries. */
static inline int gen_sphere_case(int argc, char** argv, GLenum mode) {
  case_init(argc, argv, 96, 96);
  gen_stage();
  gen_texture();
  gen_coord(GL_S, mode, NULL);
  gen_coord(GL_T, mode, NULL);
  if (mode != GL_SPHERE_MAP) gen_coord(GL_R, mode, NULL);
  log_error("after glTexGen");
  gen_sphere_at(-0.6f, 0.6f);
  if (mode != GL_SPHERE_MAP) {
    gen_select_coords(1, 2);
    gen_sphere_at(0.6f, 0.6f);
    gen_select_coords(2, 0);
    gen_sphere_at(-0.6f, -0.6f);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
  } else {
    glPushMatrix();
    glScalef(1, 1, -1); /* mirrors the normals through a negative-determinant modelview */
    gen_sphere_at(0.6f, 0.6f);
    glPopMatrix();
  }
  glPushMatrix();
  glRotatef(40, 0, 1, 0);
  glTranslatef(0.2f, -0.6f, -0.4f);
  gen_sphere_at(0, 0);
  glPopMatrix();
  log_error("after drawing");
  GLint v[3];
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &v[0]);
  glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &v[1]);
  v[2] = glIsEnabled(GL_TEXTURE_GEN_S);
  log_ints("S mode, T mode, S enabled", 3, v);
  return case_finish();
}

#endif
