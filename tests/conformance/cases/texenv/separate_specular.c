/* Texturing with lighting (GL 1.5 3.9): the environment applies to the primary colour only;
 * with GL_SEPARATE_SPECULAR_COLOR the specular colour is added after texturing, with
 * GL_SINGLE_COLOR it is in the colour the texture modulates. Two lit spheres. */
#include "env_util.h"

static void sphere_at(float x) {
  glPushMatrix();
  glTranslatef(x, 0, 0);
  glScalef(0.55f, 0.55f, 0.55f);
  case_sphere(24, 16);
  glPopMatrix();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 96, 48);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1.2, 1.2, -0.6, 0.6, -2, 2);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat pos[4] = {0.5f, 0.8f, 1.0f, 0.0f}, grey[4] = {0.5f, 0.5f, 0.5f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glMaterialfv(GL_FRONT, GL_SPECULAR, grey);
  glMaterialf(GL_FRONT, GL_SHININESS, 30);
  GLubyte img[4 * 4 * 4];
  const GLubyte a[4] = {40, 90, 220, 255}, b[4] = {230, 200, 40, 255};
  tex_checker(img, 4, 4, a, b);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  tex_params(GL_NEAREST, GL_NEAREST, GL_REPEAT);
  glEnable(GL_TEXTURE_2D);
  const GLfloat ps[4] = {1.9137f, 0.1173f, 0.0731f, 0.0377f},
                pt[4] = {0.0937f, 1.8913f, 0.1071f, 0.0213f};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_T, GL_OBJECT_PLANE, pt);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  sphere_at(-0.6f);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  sphere_at(0.6f);
  log_error("after drawing");
  GLint v;
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v);
  log_int("GL_LIGHT_MODEL_COLOR_CONTROL", v);
  return case_finish();
}
