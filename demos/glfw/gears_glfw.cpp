// softgl-glfw-gears: the classic gears in a window, turning 70 degrees a
// second. Keys: H hints, S shade model (the bore is smooth), Arrows tilt.
#include <GLFW/glfw3.h>

#include "../gear_geometry.hpp"
#include "glfw_demo.hpp"

namespace {

class Gears : public Scene {
 public:
  const char* name() const override { return "softgl-glfw-gears"; }

  void init() override {
    static const GLfloat red[4] = {0.8f, 0.1f, 0.0f, 1.0f};
    static const GLfloat green[4] = {0.0f, 0.8f, 0.2f, 1.0f};
    static const GLfloat blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};
    enableGearLighting();
    gears_[0] = makeGear(red, 1.0f, 4.0f, 1.0f, 20, 0.7f);
    gears_[1] = makeGear(green, 0.5f, 2.0f, 2.0f, 10, 0.7f);
    gears_[2] = makeGear(blue, 1.3f, 2.0f, 0.5f, 10, 0.7f);
  }

  void draw(int, double t, int w, int h) override {
    const GLfloat angle = static_cast<GLfloat>(70.0 * t);
    glViewport(0, 0, w, h);
    loadGearView(w, h);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, knobs_.nicest ? GL_NICEST : GL_FASTEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(viewX_, 1.0f, 0.0f, 0.0f);
    glRotatef(viewY_, 0.0f, 1.0f, 0.0f);
    placeGear(gears_[0], -3.0f, -2.0f, angle);
    placeGear(gears_[1], 3.1f, -2.0f, -2.0f * angle - 9.0f);
    placeGear(gears_[2], -3.1f, 4.2f, -2.0f * angle - 25.0f);
    glPopMatrix();
  }

  void key(int k) override {
    if (k == GLFW_KEY_H) knobs_.nicest = !knobs_.nicest;
    if (k == GLFW_KEY_UP) viewX_ += 5.0f;
    if (k == GLFW_KEY_DOWN) viewX_ -= 5.0f;
    if (k == GLFW_KEY_LEFT) viewY_ += 5.0f;
    if (k == GLFW_KEY_RIGHT) viewY_ -= 5.0f;
    if (k == GLFW_KEY_S) {
      // Rebuilt: the shade model is recorded in the gears' display lists.
      flatBore_ = !flatBore_;
      glDeleteLists(gears_[0], 3);
      init();
    }
  }

  std::string settings() const override {
    return std::string(knobs_.nicest ? "nicest" : "fastest") +
           (flatBore_ ? ", flat bore" : ", smooth bore");
  }

 private:
  GLuint makeGear(const GLfloat color[4], GLfloat inner, GLfloat outer, GLfloat width, GLint teeth,
                  GLfloat depth) const {
    return makeGearList(color, inner, outer, width, teeth, depth, flatBore_ ? GL_FLAT : GL_SMOOTH);
  }

  GLuint gears_[3] = {};
  GLfloat viewX_ = 20.0f, viewY_ = 30.0f;
  bool flatBore_ = false;
  CommonKnobs knobs_;
};

}  // namespace

int main(int argc, char** argv) {
  Gears gears;
  return runDemo(gears, argc, argv);
}
