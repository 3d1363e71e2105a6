// softgl-gears: the classic three lit gears, drawn off screen through OSMesa
// and written to a PNG. Plain OpenGL 1.x, as a user program would be.
#include <GL/gl.h>

#include "demo_harness.hpp"
#include "gear_geometry.hpp"

int main(int argc, char** argv) {
  DemoOptions options;
  OffscreenTarget target;
  if (!startDemo(argc, argv, "gears.png", &options, &target)) return 1;

  static const GLfloat red[4] = {0.8f, 0.1f, 0.0f, 1.0f};
  static const GLfloat green[4] = {0.0f, 0.8f, 0.2f, 1.0f};
  static const GLfloat blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};

  enableGearLighting();

  const GLuint gear1 = makeGearList(red, 1.0f, 4.0f, 1.0f, 20, 0.7f);
  const GLuint gear2 = makeGearList(green, 0.5f, 2.0f, 2.0f, 10, 0.7f);
  const GLuint gear3 = makeGearList(blue, 1.3f, 2.0f, 0.5f, 10, 0.7f);

  glViewport(0, 0, options.width, options.height);
  loadGearView(options.width, options.height);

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
