#include "gear_geometry.hpp"

#include <cmath>

static const double kPi = 3.14159265358979323846;

void drawGear(GLfloat innerRadius, GLfloat outerRadius, GLfloat width, GLint teeth,
              GLfloat toothDepth, GLenum boreShadeModel) {
  const GLfloat r0 = innerRadius;
  const GLfloat r1 = outerRadius - toothDepth / 2.0f;
  const GLfloat r2 = outerRadius + toothDepth / 2.0f;
  const GLfloat halfWidth = width * 0.5f;
  // Each tooth spans four quarter steps: rise, top, fall, gap.
  const GLfloat da = static_cast<GLfloat>(2.0 * kPi / teeth / 4.0);
  GLint i;

  glShadeModel(GL_FLAT);

  // Front face (z = +halfWidth): the ring between bore and tooth roots.
  glNormal3f(0.0f, 0.0f, 1.0f);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= teeth; i++) {
    const GLfloat a = static_cast<GLfloat>(i * 2.0 * kPi / teeth);
    glVertex3f(r0 * std::cos(a), r0 * std::sin(a), halfWidth);
    glVertex3f(r1 * std::cos(a), r1 * std::sin(a), halfWidth);
    if (i < teeth) {
      glVertex3f(r0 * std::cos(a), r0 * std::sin(a), halfWidth);
      glVertex3f(r1 * std::cos(a + 3 * da), r1 * std::sin(a + 3 * da), halfWidth);
    }
  }
  glEnd();

  // Front faces of the teeth.
  glBegin(GL_QUADS);
  for (i = 0; i < teeth; i++) {
    const GLfloat a = static_cast<GLfloat>(i * 2.0 * kPi / teeth);
    glVertex3f(r1 * std::cos(a), r1 * std::sin(a), halfWidth);
    glVertex3f(r2 * std::cos(a + da), r2 * std::sin(a + da), halfWidth);
    glVertex3f(r2 * std::cos(a + 2 * da), r2 * std::sin(a + 2 * da), halfWidth);
    glVertex3f(r1 * std::cos(a + 3 * da), r1 * std::sin(a + 3 * da), halfWidth);
  }
  glEnd();

  // Back face (z = -halfWidth), wound the other way.
  glNormal3f(0.0f, 0.0f, -1.0f);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= teeth; i++) {
    const GLfloat a = static_cast<GLfloat>(i * 2.0 * kPi / teeth);
    glVertex3f(r1 * std::cos(a), r1 * std::sin(a), -halfWidth);
    glVertex3f(r0 * std::cos(a), r0 * std::sin(a), -halfWidth);
    if (i < teeth) {
      glVertex3f(r1 * std::cos(a + 3 * da), r1 * std::sin(a + 3 * da), -halfWidth);
      glVertex3f(r0 * std::cos(a), r0 * std::sin(a), -halfWidth);
    }
  }
  glEnd();

  // Back faces of the teeth.
  glBegin(GL_QUADS);
  for (i = 0; i < teeth; i++) {
    const GLfloat a = static_cast<GLfloat>(i * 2.0 * kPi / teeth);
    glVertex3f(r1 * std::cos(a + 3 * da), r1 * std::sin(a + 3 * da), -halfWidth);
    glVertex3f(r2 * std::cos(a + 2 * da), r2 * std::sin(a + 2 * da), -halfWidth);
    glVertex3f(r2 * std::cos(a + da), r2 * std::sin(a + da), -halfWidth);
    glVertex3f(r1 * std::cos(a), r1 * std::sin(a), -halfWidth);
  }
  glEnd();

  // The outer surface: for each tooth its rising flank, top, falling flank
  // and the gap, each with its own outward normal.
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i < teeth; i++) {
    const GLfloat a = static_cast<GLfloat>(i * 2.0 * kPi / teeth);
    GLfloat u, v, len;

    glVertex3f(r1 * std::cos(a), r1 * std::sin(a), halfWidth);
    glVertex3f(r1 * std::cos(a), r1 * std::sin(a), -halfWidth);
    u = r2 * std::cos(a + da) - r1 * std::cos(a);
    v = r2 * std::sin(a + da) - r1 * std::sin(a);
    len = std::sqrt(u * u + v * v);
    u /= len;
    v /= len;
    glNormal3f(v, -u, 0.0f);
    glVertex3f(r2 * std::cos(a + da), r2 * std::sin(a + da), halfWidth);
    glVertex3f(r2 * std::cos(a + da), r2 * std::sin(a + da), -halfWidth);
    glNormal3f(std::cos(a), std::sin(a), 0.0f);
    glVertex3f(r2 * std::cos(a + 2 * da), r2 * std::sin(a + 2 * da), halfWidth);
    glVertex3f(r2 * std::cos(a + 2 * da), r2 * std::sin(a + 2 * da), -halfWidth);
    u = r1 * std::cos(a + 3 * da) - r2 * std::cos(a + 2 * da);
    v = r1 * std::sin(a + 3 * da) - r2 * std::sin(a + 2 * da);
    glNormal3f(v, -u, 0.0f);
    glVertex3f(r1 * std::cos(a + 3 * da), r1 * std::sin(a + 3 * da), halfWidth);
    glVertex3f(r1 * std::cos(a + 3 * da), r1 * std::sin(a + 3 * da), -halfWidth);
    glNormal3f(std::cos(a), std::sin(a), 0.0f);
  }
  glVertex3f(r1 * std::cos(0.0f), r1 * std::sin(0.0f), halfWidth);
  glVertex3f(r1 * std::cos(0.0f), r1 * std::sin(0.0f), -halfWidth);
  glEnd();

  // The bore, normals pointing at the axis.
  glShadeModel(boreShadeModel);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= teeth; i++) {
    const GLfloat a = static_cast<GLfloat>(i * 2.0 * kPi / teeth);
    glNormal3f(-std::cos(a), -std::sin(a), 0.0f);
    glVertex3f(r0 * std::cos(a), r0 * std::sin(a), -halfWidth);
    glVertex3f(r0 * std::cos(a), r0 * std::sin(a), halfWidth);
  }
  glEnd();
}

void enableGearLighting() {
  static const GLfloat lightPosition[4] = {5.0f, 5.0f, 10.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, lightPosition);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
}

void loadGearView(int width, int height) {
  const GLdouble aspect = static_cast<GLdouble>(height) / width;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -aspect, aspect, 5.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -40.0f);
}

GLuint makeGearList(const GLfloat color[4], GLfloat inner, GLfloat outer, GLfloat width,
                    GLint teeth, GLfloat toothDepth, GLenum boreShadeModel) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
  drawGear(inner, outer, width, teeth, toothDepth, boreShadeModel);
  glEndList();
  return list;
}

void placeGear(GLuint list, GLfloat x, GLfloat y, GLfloat turn) {
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glRotatef(turn, 0.0f, 0.0f, 1.0f);
  glCallList(list);
  glPopMatrix();
}
