// softgl-glfw-lights: two coloured spot lights sweeping over a tessellated
// floor, an open cylinder whose inside shows the back material (two-sided
// lighting), and cubes coloured per vertex through glColorMaterial.
// Keys: H hints, S shade model, T floor tessellation (8..128), L local viewer.
#include <GLFW/glfw3.h>

#include <cmath>

#include "glfw_demo.hpp"

namespace {

const double kPi = 3.14159265358979323846;

class Lights : public Scene {
 public:
  const char* name() const override { return "softgl-glfw-lights"; }

  void init() override {
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    const GLfloat ambient[4] = {0.08f, 0.08f, 0.1f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    const GLfloat warm[4] = {1.0f, 0.75f, 0.4f, 1.0f}, cool[4] = {0.35f, 0.55f, 1.0f, 1.0f};
    const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    spot(GL_LIGHT0, warm, white, 22.0f, 12.0f);
    spot(GL_LIGHT1, cool, white, 30.0f, 6.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
  }

  void draw(int, double t, int w, int h) override {
    knobs_.apply();
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, localViewer_ ? GL_TRUE : GL_FALSE);
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double aspect = static_cast<double>(w) / h;
    glFrustum(-0.6 * aspect, 0.6 * aspect, -0.6, 0.6, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -1.0f, -9.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(static_cast<GLfloat>(10.0 * t), 0.0f, 1.0f, 0.0f);
    glClearColor(0.02f, 0.02f, 0.03f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    // The spots circle the scene, aimed at its centre.
    placeSpot(GL_LIGHT0, 1.3 * t, 3.5f);
    placeSpot(GL_LIGHT1, -0.9 * t + 2.0, 4.0f);

    floor();
    openCylinder();
    colouredCubes(t);
  }

  void key(int k) override {
    if (k == GLFW_KEY_H) knobs_.nicest = !knobs_.nicest;
    if (k == GLFW_KEY_S) knobs_.smooth = !knobs_.smooth;
    if (k == GLFW_KEY_L) localViewer_ = !localViewer_;
    if (k == GLFW_KEY_T) tessellation_ = tessellation_ >= 128 ? 8 : tessellation_ * 2;
  }

  std::string settings() const override {
    return knobs_.describe() + ", floor " + std::to_string(tessellation_) + "^2" +
           (localViewer_ ? ", local viewer" : "");
  }

 private:
  static void spot(GLenum light, const GLfloat* diffuse, const GLfloat* specular, float cutoff,
                   float exponent) {
    glLightfv(light, GL_DIFFUSE, diffuse);
    glLightfv(light, GL_SPECULAR, specular);
    glLightf(light, GL_SPOT_CUTOFF, cutoff);
    glLightf(light, GL_SPOT_EXPONENT, exponent);
    glLightf(light, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(light, GL_LINEAR_ATTENUATION, 0.05f);
  }

  static void placeSpot(GLenum light, double angle, float height) {
    const GLfloat pos[4] = {static_cast<GLfloat>(4.0 * std::cos(angle)), height,
                            static_cast<GLfloat>(4.0 * std::sin(angle)), 1.0f};
    const GLfloat dir[3] = {-pos[0], -height, -pos[2]};
    glLightfv(light, GL_POSITION, pos);
    glLightfv(light, GL_SPOT_DIRECTION, dir);
  }

  void floor() const {
    const GLfloat grey[4] = {0.7f, 0.7f, 0.7f, 1.0f}, spec[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    // Spot lights are evaluated per vertex: the finer the floor, the rounder the pools.
    const int n = tessellation_;
    const float size = 10.0f, step = size / n;
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (int i = 0; i < n; ++i) {
      glBegin(GL_QUAD_STRIP);
      for (int j = 0; j <= n; ++j) {
        const float x = -size / 2 + j * step, z = -size / 2 + i * step;
        glVertex3f(x, 0.0f, z);
        glVertex3f(x, 0.0f, z + step);
      }
      glEnd();
    }
  }

  static void openCylinder() {
    const GLfloat outside[4] = {0.9f, 0.2f, 0.15f, 1.0f}, inside[4] = {0.95f, 0.9f, 0.2f, 1.0f};
    const GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, outside);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, inside);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 60.0f);
    const int slices = 40;
    glBegin(GL_QUAD_STRIP);
    // Three quarters of a tube, so that its back faces are seen through the gap.
    for (int i = 0; i <= slices; ++i) {
      const double a = 1.5 * kPi * i / slices;
      const GLfloat c = static_cast<GLfloat>(std::cos(a)), s = static_cast<GLfloat>(std::sin(a));
      glNormal3f(c, 0.0f, s);
      glVertex3f(1.2f * c, 0.0f, 1.2f * s);
      glVertex3f(1.2f * c, 2.2f, 1.2f * s);
    }
    glEnd();
  }

  static void colouredCubes(double t) {
    // glColor drives ambient and diffuse; specular stays the material's.
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    for (int k = 0; k < 3; ++k) {
      glPushMatrix();
      const double a = 2.0 * kPi * k / 3.0 + 0.3;
      glTranslatef(static_cast<GLfloat>(3.0 * std::cos(a)), 0.5f,
                   static_cast<GLfloat>(3.0 * std::sin(a)));
      glRotatef(static_cast<GLfloat>(40.0 * t + 30.0 * k), 0.3f, 1.0f, 0.2f);
      cube();
      glPopMatrix();
    }
    glDisable(GL_COLOR_MATERIAL);
  }

  static void cube() {
    // Per face: the outward normal and two edges u, v with u x v = n, so
    // that -u-v, +u-v, +u+v, -u+v winds counter-clockwise seen from outside.
    static const GLfloat face[6][3][3] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}};
    static const GLfloat colour[6][3] = {{1, 0.3f, 0.3f}, {0.3f, 1, 0.3f}, {0.3f, 0.3f, 1},
                                         {1, 1, 0.3f},    {0.3f, 1, 1},    {1, 0.3f, 1}};
    static const GLfloat corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; ++f) {
      const GLfloat* n = face[f][0];
      const GLfloat* u = face[f][1];
      const GLfloat* v = face[f][2];
      glNormal3fv(n);
      for (int c = 0; c < 4; ++c) {
        // Each corner a little different: colour varies across the face.
        glColor3f(colour[f][0] * (0.6f + 0.1f * c), colour[f][1], colour[f][2]);
        glVertex3f(0.5f * (n[0] + corner[c][0] * u[0] + corner[c][1] * v[0]),
                   0.5f * (n[1] + corner[c][0] * u[1] + corner[c][1] * v[1]),
                   0.5f * (n[2] + corner[c][0] * u[2] + corner[c][1] * v[2]));
      }
    }
    glEnd();
  }

  CommonKnobs knobs_;
  bool localViewer_ = false;
  int tessellation_ = 32;
};

}  // namespace

int main(int argc, char** argv) {
  Lights scene;
  return runDemo(scene, argc, argv);
}
