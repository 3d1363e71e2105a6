// softgl-glfw-reflection: gears over a mirror floor (the reflection is drawn
// only where the stencil buffer marks the floor), the floor blended over
// it, and three coloured glass panes blended back to front.
// Keys: R reflection, B blend function of the panes (alpha / additive),
// H hints, S shade model.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

#include "../gear_geometry.hpp"
#include "glfw_demo.hpp"

namespace {

class Reflection : public Scene {
 public:
  const char* name() const override { return "softgl-glfw-reflection"; }

  void init() override {
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    const GLfloat red[4] = {0.8f, 0.15f, 0.05f, 1.0f}, gold[4] = {0.85f, 0.65f, 0.1f, 1.0f};
    gears_[0] = makeGearList(red, 0.4f, 1.4f, 0.5f, 16, 0.35f);
    gears_[1] = makeGearList(gold, 0.3f, 0.9f, 0.6f, 10, 0.35f);
    glClearColor(0.05f, 0.05f, 0.08f, 0.0f);
    glClearStencil(0);
  }

  void draw(int, double t, int w, int h) override {
    knobs_.apply();
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double aspect = static_cast<double>(w) / h;
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -1.2f, -8.0f);
    glRotatef(22.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(static_cast<GLfloat>(15.0 * t), 0.0f, 1.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    const GLfloat light[4] = {2.0f, 5.0f, 3.0f, 0.0f};
    const float angle = static_cast<float>(60.0 * t);

    if (reflect_) {
      // 1. Mark the floor in the stencil buffer, drawing nothing visible.
      glEnable(GL_STENCIL_TEST);
      glStencilFunc(GL_ALWAYS, 1, 0xff);
      glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glDepthMask(GL_FALSE);
      floor(1.0f);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glDepthMask(GL_TRUE);
      // 2. The mirrored scene, only on the floor; mirroring flips winding.
      glStencilFunc(GL_EQUAL, 1, 0xff);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
      glPushMatrix();
      glScalef(1.0f, -1.0f, 1.0f);
      glLightfv(GL_LIGHT0, GL_POSITION, light);
      glFrontFace(GL_CW);
      objects(angle);
      glFrontFace(GL_CCW);
      glPopMatrix();
      glDisable(GL_STENCIL_TEST);
    }
    // 3. The floor, blended over its reflection.
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    floor(reflect_ ? 0.65f : 1.0f);
    glDisable(GL_BLEND);
    // 4. The scene itself, then the panes.
    objects(angle);
    panes(t);
  }

  void key(int k) override {
    if (k == GLFW_KEY_R) reflect_ = !reflect_;
    if (k == GLFW_KEY_B) additive_ = !additive_;
    if (k == GLFW_KEY_H) knobs_.nicest = !knobs_.nicest;
    if (k == GLFW_KEY_S) knobs_.smooth = !knobs_.smooth;
  }

  std::string settings() const override {
    return knobs_.describe() + (reflect_ ? ", reflection" : ", no reflection") +
           (additive_ ? ", additive panes" : ", alpha panes");
  }

 private:
  // A chequered square at y = 0 whose alpha lets the reflection through.
  static void floor(float alpha) {
    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    const int n = 8;
    const float size = 8.0f, step = size / n;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const float shade = ((i + j) % 2) ? 0.75f : 0.35f;
        glColor4f(shade, shade, shade * 1.1f, alpha);
        const float x = -size / 2 + i * step, z = -size / 2 + j * step;
        glVertex3f(x, 0.0f, z);
        glVertex3f(x, 0.0f, z + step);
        glVertex3f(x + step, 0.0f, z + step);
        glVertex3f(x + step, 0.0f, z);
      }
    glEnd();
    glEnable(GL_LIGHTING);
  }

  void objects(float angle) const {
    glPushMatrix();
    glTranslatef(-0.9f, 1.6f, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glCallList(gears_[0]);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.25f, 1.6f, 0.0f);
    glRotatef(-1.6f * angle - 8.0f, 0.0f, 0.0f, 1.0f);
    glCallList(gears_[1]);
    glPopMatrix();
  }

  // Three vertical panes around the gears, drawn far to near with depth
  // writes off so that each is seen through the nearer ones.
  void panes(double t) const {
    struct Pane {
      float angle, r, g, b;
    };
    const Pane panes[3] = {
        {0.0f, 1.0f, 0.2f, 0.2f}, {120.0f, 0.2f, 1.0f, 0.3f}, {240.0f, 0.3f, 0.4f, 1.0f}};
    // Eye-space depth of each pane's centre decides the order.
    const float view = static_cast<float>(15.0 * t) * 3.14159265f / 180.0f;
    int order[3] = {0, 1, 2};
    auto depth = [&](int i) {
      const float a = panes[i].angle * 3.14159265f / 180.0f + view;
      return std::cos(a);  // larger: nearer the viewer
    };
    std::sort(order, order + 3, [&](int a, int b) { return depth(a) < depth(b); });
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, additive_ ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (int i : order) {
      glPushMatrix();
      glRotatef(panes[i].angle, 0.0f, 1.0f, 0.0f);
      glTranslatef(0.0f, 0.0f, 2.6f);
      glColor4f(panes[i].r, panes[i].g, panes[i].b, 0.4f);
      glBegin(GL_QUADS);
      glVertex3f(-1.2f, 0.2f, 0.0f);
      glVertex3f(1.2f, 0.2f, 0.0f);
      glVertex3f(1.2f, 2.8f, 0.0f);
      glVertex3f(-1.2f, 2.8f, 0.0f);
      glEnd();
      glPopMatrix();
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_LIGHTING);
  }

  GLuint gears_[2] = {};
  bool reflect_ = true, additive_ = false;
  CommonKnobs knobs_;
};

}  // namespace

int main(int argc, char** argv) {
  Reflection scene;
  return runDemo(scene, argc, argv);
}
