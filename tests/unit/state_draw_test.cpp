// Through the entry points with a real framebuffer: glClear, glRect and
// glBegin/glEnd reach the pipeline, display lists capture copied parameters.
#include <array>
#include <vector>

#include <GL/gl.h>
#include <gtest/gtest.h>

#include "state/core/context.hpp"

namespace softgl::state {
namespace {

struct CurrentContext {
  std::vector<uint8_t> pixels;
  raster::Framebuffer fb;
  Context ctx{ContextConfig{}};
  CurrentContext(int w, int h) : pixels(static_cast<size_t>(w * h * 4), 0) {
    fb.color = {pixels.data(), w, h, w * 4, true, raster::ColorFormat::RGBA8, true};
    fb.depth.bits = 24;
    fb.resizeAncillary();
    bindFramebuffer(ctx, &fb);
    setCurrentContext(&ctx);
  }
  ~CurrentContext() { setCurrentContext(nullptr); }
  const uint8_t* at(int x, int y) const {
    return &pixels[static_cast<size_t>((y * fb.width() + x) * 4)];
  }
};

TEST(StateDraw, FirstBindSetsViewportAndScissor) {
  CurrentContext c(8, 6);
  EXPECT_EQ(c.ctx.viewport.width, 8);
  EXPECT_EQ(c.ctx.viewport.height, 6);
  EXPECT_EQ(c.ctx.scissor.width, 8);
  glViewport(1, 1, 2, 2);
  raster::Framebuffer other = c.fb;
  bindFramebuffer(c.ctx, &other);  // later binds keep the user's viewport
  EXPECT_EQ(c.ctx.viewport.width, 2);
  bindFramebuffer(c.ctx, &c.fb);
}

TEST(StateDraw, ClearHonoursScissorAndColorMask) {
  CurrentContext c(4, 4);
  glClearColor(1, 0.5f, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(c.at(3, 3)[0], 255);
  EXPECT_EQ(c.at(3, 3)[1], 128);
  glClearColor(0, 0, 1, 0);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 2, 2);
  glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  const uint8_t* in = c.at(1, 1);
  EXPECT_EQ(in[0], 255);  // red masked
  EXPECT_EQ(in[1], 0);
  EXPECT_EQ(in[2], 255);
  EXPECT_EQ(c.at(2, 2)[2], 0);  // outside the scissor box
}

TEST(StateDraw, RectCoversItsPixels) {
  CurrentContext c(4, 4);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 4, 0, 4, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glColor3ub(255, 0, 0);
  glRecti(1, 1, 3, 3);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const bool inside = x >= 1 && x < 3 && y >= 1 && y < 3;
      EXPECT_EQ(c.at(x, y)[0], inside ? 255 : 0) << x << "," << y;
    }
  }
}

TEST(StateDraw, DisplayListsStoreCopiesOfPointerArguments) {
  CurrentContext c(2, 2);
  std::array<GLfloat, 4> diffuse{0.25f, 0.5f, 0.75f, 1};
  std::array<GLdouble, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 7, 0, 0, 1};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse.data());
  glLoadMatrixd(m.data());
  glEndList();
  diffuse.fill(0);
  m.fill(0);
  EXPECT_EQ(c.ctx.lighting.lights[1].diffuse, glm::vec4(0, 0, 0, 1));  // compiled, not executed
  glCallList(list);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(c.ctx.lighting.lights[1].diffuse, glm::vec4(0.25f, 0.5f, 0.75f, 1));
  EXPECT_EQ(c.ctx.transform.modelview.top()[3][0], 7.0);
}

}  // namespace
}  // namespace softgl::state
