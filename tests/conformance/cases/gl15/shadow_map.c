/* Shadow mapping with a depth texture (GL 1.4 §3.8.14, §3.8.16): the scene's depth from a
 * light looking straight down is copied into a GL_DEPTH_COMPONENT texture with
 * glCopyTexImage2D; the camera pass generates world-space coordinates with EYE_LINEAR texgen
 * and the texture matrix takes them into the light's clip space, biased to [0,1]. The
 * comparison (LEQUAL, as LUMINANCE so that alpha stays 1, MODULATE) darkens the floor under the red
 * occluder. */
#include "case.h"

#include <GL/glext.h>

static void light_view(void) {
  glFrustum(-1, 1, -1, 1, 1, 10);
  glRotatef(90, 1, 0, 0);
  glTranslatef(0, -4, 0);
}

static void scene(void) {
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);  // the floor, y = 0
  glVertex3f(-2, 0, -2);
  glVertex3f(-2, 0, 2);
  glVertex3f(2, 0, 2);
  glVertex3f(2, 0, -2);
  glColor3f(1, 0.2f, 0.2f);  // the occluder, y = 1
  glVertex3f(-0.5f, 1, -0.5f);
  glVertex3f(-0.5f, 1, 0.5f);
  glVertex3f(0.5f, 1, 0.5f);
  glVertex3f(0.5f, 1, -0.5f);
  glEnd();
}

int main(int argc, char** argv) {
  case_init(argc, argv, 128, 128);
  glEnable(GL_DEPTH_TEST);

  /* Pass 1: depth from the light into the lower-left 64x64, pushed back by the offset. */
  glViewport(0, 0, 64, 64);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  light_view();
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2, 4);
  scene();
  glDisable(GL_POLYGON_OFFSET_FILL);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 64, 64, 0);
  log_error("copy depth");
  GLint bits = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &bits);
  log_int("depth size nonzero", bits > 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

  /* Pass 2: the camera. Eye planes given under the camera's modelview yield world coordinates. */
  glViewport(0, 0, 128, 128);
  glClearColor(0.2f, 0.2f, 0.4f, 1);  // no x.5 ties in 8 bits
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -6);
  glRotatef(40, 1, 0, 0);
  static const GLfloat planes[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
  static const GLenum enables[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                    GL_TEXTURE_GEN_Q};
  for (int i = 0; i < 4; ++i) {
    glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(coords[i], GL_EYE_PLANE, planes[i]);
    glEnable(enables[i]);
  }
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0.5f);
  glScalef(0.5f, 0.5f, 0.5f);
  light_view();
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_TEXTURE_2D);
  scene();
  log_error("camera pass");

  /* The floor in the open (lit) and inside the shadow, read back. */
  GLubyte lit[4], shadowed[4];
  glReadPixels(64, 40, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, lit);
  glReadPixels(64, 63, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, shadowed);
  log_bytes("floor lit", 4, lit);
  log_bytes("floor under the occluder", 4, shadowed);
  return case_finish();
}
