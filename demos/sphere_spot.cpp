// softgl-sphere: a smooth lit gluSphere under two spot lights. A clip plane
// cuts a window into the front of the sphere; two-sided lighting shades the
// inside (seen through it) with the back material.
#include <GL/gl.h>
#include <GL/glu.h>

#include "demo_harness.hpp"

static void spotLight(GLenum light, const GLfloat position[4], const GLfloat direction[3],
                      const GLfloat diffuse[4], GLfloat cutoff, GLfloat exponent) {
  static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glLightfv(light, GL_POSITION, position);
  glLightfv(light, GL_SPOT_DIRECTION, direction);
  glLightf(light, GL_SPOT_CUTOFF, cutoff);
  glLightf(light, GL_SPOT_EXPONENT, exponent);
  glLightfv(light, GL_DIFFUSE, diffuse);
  glLightfv(light, GL_SPECULAR, white);
  glLightf(light, GL_LINEAR_ATTENUATION, 0.05f);
  glEnable(light);
}

int main(int argc, char** argv) {
  DemoOptions options;
  OffscreenTarget target;
  if (!startDemo(argc, argv, "sphere.png", &options, &target)) return 1;

  glViewport(0, 0, options.width, options.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(35.0, static_cast<GLdouble>(options.width) / options.height, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

  // Lights in world space (the modelview now holds only the camera).
  static const GLfloat warmPosition[4] = {-3.0f, 3.0f, 4.0f, 1.0f};
  static const GLfloat warmDirection[3] = {3.0f, -3.0f, -4.0f};
  static const GLfloat warm[4] = {1.0f, 0.85f, 0.6f, 1.0f};
  static const GLfloat coolPosition[4] = {3.0f, -1.5f, 4.0f, 1.0f};
  static const GLfloat coolDirection[3] = {-3.0f, 1.5f, -4.0f};
  static const GLfloat cool[4] = {0.45f, 0.65f, 1.0f, 1.0f};
  spotLight(GL_LIGHT0, warmPosition, warmDirection, warm, 14.0f, 8.0f);
  spotLight(GL_LIGHT1, coolPosition, coolDirection, cool, 18.0f, 4.0f);

  static const GLfloat ambient[4] = {0.12f, 0.12f, 0.12f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);

  static const GLfloat frontDiffuse[4] = {0.85f, 0.25f, 0.2f, 1.0f};
  static const GLfloat backDiffuse[4] = {0.2f, 0.75f, 0.35f, 1.0f};
  static const GLfloat specular[4] = {0.7f, 0.7f, 0.7f, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, frontDiffuse);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, backDiffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
  glMaterialf(GL_BACK, GL_SHININESS, 10.0f);

  glEnable(GL_LIGHTING);
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glPushMatrix();
  glRotatef(static_cast<GLfloat>(options.angle), 0.0f, 1.0f, 0.0f);
  glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  // Keep z <= 0.9 in sphere coordinates: the cap facing the camera is cut away.
  static const GLdouble window[4] = {0.0, 0.0, -1.0, 0.9};
  glClipPlane(GL_CLIP_PLANE0, window);
  glEnable(GL_CLIP_PLANE0);

  GLUquadric* sphere = gluNewQuadric();
  gluQuadricNormals(sphere, GLU_SMOOTH);
  gluSphere(sphere, 1.5, 48, 32);
  gluDeleteQuadric(sphere);
  glPopMatrix();

  return finishDemo("softgl-sphere", options, &target);
}
