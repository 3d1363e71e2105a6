// softgl-gears: the classic three lit gears, drawn off screen through OSMesa
// and written to a PNG. Plain OpenGL 1.x, as a user program would be.
#include <GL/gl.h>

#include <cmath>

#include "demo_harness.hpp"

static const double kPi = 3.14159265358979323846;

// One gear around the z axis, centred on z = 0: a ring from innerRadius to
// the tooth roots, `teeth` teeth of depth toothDepth around outerRadius, and
// `width` thick. Faces are flat shaded; only the inner bore is smooth.
static void gear(GLfloat innerRadius, GLfloat outerRadius, GLfloat width, GLint teeth,
                 GLfloat toothDepth) {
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

  // The bore, smooth shaded, normals pointing at the axis.
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= teeth; i++) {
    const GLfloat a = static_cast<GLfloat>(i * 2.0 * kPi / teeth);
    glNormal3f(-std::cos(a), -std::sin(a), 0.0f);
    glVertex3f(r0 * std::cos(a), r0 * std::sin(a), -halfWidth);
    glVertex3f(r0 * std::cos(a), r0 * std::sin(a), halfWidth);
  }
  glEnd();
}

static GLuint makeGear(const GLfloat color[4], GLfloat inner, GLfloat outer, GLfloat width,
                       GLint teeth, GLfloat toothDepth) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
  gear(inner, outer, width, teeth, toothDepth);
  glEndList();
  return list;
}

static void placeGear(GLuint list, GLfloat x, GLfloat y, GLfloat turn) {
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glRotatef(turn, 0.0f, 0.0f, 1.0f);
  glCallList(list);
  glPopMatrix();
}

int main(int argc, char** argv) {
  DemoOptions options;
  OffscreenTarget target;
  if (!startDemo(argc, argv, "gears.png", &options, &target)) return 1;

  static const GLfloat lightPosition[4] = {5.0f, 5.0f, 10.0f, 0.0f};
  static const GLfloat red[4] = {0.8f, 0.1f, 0.0f, 1.0f};
  static const GLfloat green[4] = {0.0f, 0.8f, 0.2f, 1.0f};
  static const GLfloat blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};

  glLightfv(GL_LIGHT0, GL_POSITION, lightPosition);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);

  const GLuint gear1 = makeGear(red, 1.0f, 4.0f, 1.0f, 20, 0.7f);
  const GLuint gear2 = makeGear(green, 0.5f, 2.0f, 2.0f, 10, 0.7f);
  const GLuint gear3 = makeGear(blue, 1.3f, 2.0f, 0.5f, 10, 0.7f);

  // A frustum 2 wide at the near plane, as tall as the window's aspect.
  const GLdouble aspect = static_cast<GLdouble>(options.height) / options.width;
  glViewport(0, 0, options.width, options.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1.0, 1.0, -aspect, aspect, 5.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -40.0f);

  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const GLfloat angle = static_cast<GLfloat>(options.angle);
  glPushMatrix();
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
  glRotatef(0.0f, 0.0f, 0.0f, 1.0f);
  placeGear(gear1, -3.0f, -2.0f, angle);
  placeGear(gear2, 3.1f, -2.0f, -2.0f * angle - 9.0f);
  placeGear(gear3, -3.1f, 4.2f, -2.0f * angle - 25.0f);
  glPopMatrix();

  glDeleteLists(gear1, 1);
  glDeleteLists(gear2, 1);
  glDeleteLists(gear3, 1);
  return finishDemo("softgl-gears", options, &target);
}
