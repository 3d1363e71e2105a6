// glRasterPos/glWindowPos, glDrawPixels, glCopyPixels and glBitmap through the
// entry points: the raster position and its valid bit, zoom coverage, the
// fragment path (depth test), stencil writes, overlapping copies, bitmaps and
// display-list capture of client images.
#define GL_GLEXT_PROTOTYPES
#include <array>
#include <cmath>
#include <vector>

#include "raster/framebuffer_access.hpp"
#include "state_queries_support.hpp"

#include <GL/glext.h>

namespace softgl {
namespace {

using state::apitest::error;
using state::apitest::getInt;
using state::apitest::TestContext;

void pixelProjection(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

std::array<float, 4> rasterPos() {
  std::array<float, 4> v{};
  glGetFloatv(GL_CURRENT_RASTER_POSITION, v.data());
  return v;
}

// Red channel of each pixel of row y, as 0/1 for "drawn" (non-zero).
std::vector<int> redRow(const TestContext& t, int y) {
  std::vector<int> r;
  for (int x = 0; x < t.fb.width(); ++x) r.push_back(t.at(x, y)[0]);
  return r;
}

TEST(StatePixelRect, RasterPosTransformsAndClips) {
  TestContext t(8, 8);
  pixelProjection(8, 8);
  glColor4f(0.5f, 0.25f, 1.0f, 1.0f);
  glTexCoord4f(1, 2, 3, 4);
  glRasterPos3f(2.5f, 3.0f, 0.0f);
  auto p = rasterPos();
  EXPECT_FLOAT_EQ(p[0], 2.5f);
  EXPECT_FLOAT_EQ(p[1], 3.0f);
  EXPECT_FLOAT_EQ(p[2], 0.5f);
  EXPECT_FLOAT_EQ(p[3], 1.0f);
  EXPECT_EQ(getInt(GL_CURRENT_RASTER_POSITION_VALID), 1);
  std::array<float, 4> c{}, tc{};
  glGetFloatv(GL_CURRENT_RASTER_COLOR, c.data());
  glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, tc.data());
  EXPECT_EQ(c, (std::array<float, 4>{0.5f, 0.25f, 1.0f, 1.0f}));
  EXPECT_EQ(tc, (std::array<float, 4>{1, 2, 3, 4}));
  glTranslatef(0, 0, -0.5f);
  glRasterPos2f(3, 4);
  EXPECT_FLOAT_EQ(state::apitest::getFloat(GL_CURRENT_RASTER_DISTANCE), std::sqrt(25.25f));
  glLoadIdentity();
  glColor3f(0, 1, 0);
  glRasterPos2f(-1, 4);  // outside the view volume
  EXPECT_EQ(getInt(GL_CURRENT_RASTER_POSITION_VALID), 0);
  glGetFloatv(GL_CURRENT_RASTER_COLOR, c.data());
  EXPECT_EQ(c[1], 0.25f);     // an invalid position keeps the old values
  glRasterPos4f(1, 1, 0, 0);  // w = 0: outside x <= w
  EXPECT_EQ(getInt(GL_CURRENT_RASTER_POSITION_VALID), 0);
  glRasterPos4f(0, 0, 0, 0);  // (0, 0, 0, 0) satisfies -w <= x, y, z <= w
  EXPECT_EQ(getInt(GL_CURRENT_RASTER_POSITION_VALID), 1);
  EXPECT_EQ(rasterPos(), (std::array<float, 4>{4.0f, 4.0f, 0.5f, 0.0f}));
  glWindowPos2i(-3, 100);  // always valid, not clipped
  p = rasterPos();
  EXPECT_EQ(getInt(GL_CURRENT_RASTER_POSITION_VALID), 1);
  EXPECT_EQ(p[0], -3.0f);
  EXPECT_EQ(p[1], 100.0f);
  EXPECT_EQ(p[2], 0.0f);
  glDepthRange(0.25, 0.75);
  glWindowPos3f(0, 0, 2.0f);  // z clamped, then mapped by the depth range
  EXPECT_FLOAT_EQ(rasterPos()[2], 0.75f);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glBegin(GL_POINTS);
  glRasterPos2f(0, 0);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
}

TEST(StatePixelRect, RasterPosIsLit) {
  TestContext t(8, 8);
  glEnable(GL_LIGHTING);
  const GLfloat amb[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  const GLfloat emission[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
  glColor3f(1, 0, 0);
  glRasterPos2f(0, 0);
  std::array<float, 4> c{};
  glGetFloatv(GL_CURRENT_RASTER_COLOR, c.data());
  EXPECT_FLOAT_EQ(c[0], 0.25f);
  EXPECT_FLOAT_EQ(c[1], 0.5f);
  EXPECT_FLOAT_EQ(c[2], 0.75f);
}

TEST(StatePixelRect, DrawPixelsPlacesAndZoomsGroups) {
  TestContext t(8, 4);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const std::array<GLubyte, 3> lum = {10, 20, 30};
  glWindowPos2f(1.0f, 0.0f);
  glDrawPixels(3, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum.data());
  EXPECT_EQ(redRow(t, 0), (std::vector<int>{0, 10, 20, 30, 0, 0, 0, 0}));
  EXPECT_EQ(t.at(2, 0)[1], 20);  // luminance fills R, G and B
  EXPECT_EQ(t.at(2, 0)[3], 255);
  // Zoom 2 from x = 0.5: group n covers centres in [0.5 + 2n, 2.5 + 2n).
  glWindowPos2f(0.5f, 1.0f);
  glPixelZoom(2.0f, 1.0f);
  glDrawPixels(3, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum.data());
  EXPECT_EQ(redRow(t, 1), (std::vector<int>{10, 10, 20, 20, 30, 30, 0, 0}));
  // Negative zoom draws leftwards from the raster position.
  glWindowPos2f(7.0f, 2.0f);
  glPixelZoom(-1.0f, 1.0f);
  glDrawPixels(3, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum.data());
  EXPECT_EQ(redRow(t, 2), (std::vector<int>{0, 0, 0, 0, 30, 20, 10, 0}));
  // Fractional zoom: 0.5 covers a pixel centre with every other group.
  glWindowPos2f(0.0f, 3.0f);
  glPixelZoom(0.5f, 1.0f);
  const std::array<GLubyte, 6> six = {1, 2, 3, 4, 5, 6};
  glDrawPixels(6, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, six.data());
  EXPECT_EQ(redRow(t, 3), (std::vector<int>{2, 4, 6, 0, 0, 0, 0, 0}));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StatePixelRect, DrawPixelsFragmentsMeetTheDepthTest) {
  TestContext t(4, 1);
  glClearDepth(0.5);
  glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  const std::array<GLubyte, 16> white = {255, 255, 255, 255, 255, 255, 255, 255,
                                         255, 255, 255, 255, 255, 255, 255, 255};
  glWindowPos3f(0, 0, 0.75f);  // behind: fails GL_LESS
  glDrawPixels(4, 1, GL_RGBA, GL_UNSIGNED_BYTE, white.data());
  EXPECT_EQ(t.at(0, 0)[0], 0);
  glWindowPos3f(0, 0, 0.25f);
  glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, white.data());
  EXPECT_EQ(t.at(1, 0)[0], 255);
  EXPECT_EQ(t.at(2, 0)[0], 0);
  // Depth images: each group's depth, the raster colour.
  const std::array<GLfloat, 4> z = {0.0f, 0.9f, 0.1f, 0.6f};
  glColor3f(0, 0, 1);
  glWindowPos2f(0, 0);
  glDepthFunc(GL_ALWAYS);
  glDrawPixels(4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z.data());
  std::array<GLfloat, 4> back{};
  glReadPixels(0, 0, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, back.data());
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(back[size_t(i)], z[size_t(i)], 1e-6);
  EXPECT_EQ(t.at(3, 0)[2], 255);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StatePixelRect, StencilDrawAndCopyUseTheWriteMask) {
  TestContext t(4, 2);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);
  glStencilMask(0x0F);
  const std::array<GLubyte, 4> s = {0xFF, 0x12, 0x03, 0x40};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glWindowPos2i(0, 0);
  glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s.data());
  std::array<GLubyte, 8> out{};
  glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[0], 0x0F);
  EXPECT_EQ(out[1], 0x02);
  EXPECT_EQ(out[3], 0x00);
  glStencilMask(0xFF);
  glWindowPos2i(1, 1);
  glCopyPixels(0, 0, 4, 1, GL_STENCIL);
  glReadPixels(0, 1, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[1], 0x0F);
  EXPECT_EQ(out[3], 0x03);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StatePixelRect, CopyPixelsOverlapReadsTheSourceFirst) {
  TestContext t(6, 1);
  for (int x = 0; x < 6; ++x)
    raster::writeColor(t.fb, x, 0, {static_cast<float>(x) / 255.0f * 10.0f, 0, 0, 1});
  glWindowPos2i(1, 0);
  glCopyPixels(0, 0, 5, 1, GL_COLOR);
  EXPECT_EQ(redRow(t, 0), (std::vector<int>{0, 0, 10, 20, 30, 40}));
  // A source partly outside the window makes fragments only where it is inside.
  glWindowPos2i(0, 0);
  glCopyPixels(-2, 0, 4, 1, GL_COLOR);
  EXPECT_EQ(redRow(t, 0), (std::vector<int>{0, 0, 0, 0, 30, 40}));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StatePixelRect, BitmapDrawsOnesAndMovesTheRasterPosition) {
  TestContext t(8, 2);
  glColor3f(1, 1, 1);
  glWindowPos2f(2.7f, 0.2f);
  glColor3f(0, 0, 0);                    // the colour was latched at glWindowPos
  const GLubyte bits[2] = {0xA0, 0x00};  // rows of 1 byte, alignment 1
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBitmap(3, 1, 1.0f, 0.0f, 4.0f, 1.0f, bits);  // lower left = floor(2.7 - 1) = 1
  EXPECT_EQ(redRow(t, 0), (std::vector<int>{0, 255, 0, 255, 0, 0, 0, 0}));
  auto p = rasterPos();
  EXPECT_FLOAT_EQ(p[0], 6.7f);
  EXPECT_FLOAT_EQ(p[1], 1.2f);
  // An invalid raster position: nothing drawn, no move.
  pixelProjection(8, 2);
  glRasterPos2f(-5, 0);
  glBitmap(3, 1, 0, 0, 4, 0, bits);
  EXPECT_EQ(getInt(GL_CURRENT_RASTER_POSITION_VALID), 0);
  glBitmap(-1, 1, 0, 0, 0, 0, bits);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
}

TEST(StatePixelRect, DisplayListsCopyTheImageAtCompileTime) {
  TestContext t(4, 1);
  std::array<GLubyte, 4> lum = {50, 60, 70, 80};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glWindowPos2i(0, 0);
  glDrawPixels(4, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum.data());
  glEndList();
  EXPECT_EQ(t.at(0, 0)[0], 0);
  lum = {1, 1, 1, 1};
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);  // the compile-time unpack state holds
  glCallList(list);
  EXPECT_EQ(redRow(t, 0), (std::vector<int>{50, 60, 70, 80}));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StatePixelRect, DrawAndCopyErrors) {
  TestContext t(4, 4, 0, 0);
  GLubyte buf[64] = {};
  glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glDrawPixels(1, 1, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glDrawPixels(1, 1, GL_RGBA, GL_TEXTURE_2D, buf);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, buf);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, buf);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, buf);  // no depth buffer
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buf);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glDrawPixels(1, 1, GL_COLOR_INDEX, GL_BITMAP, buf);  // colour indices go through the maps
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glCopyPixels(0, 0, 1, 1, GL_RGBA);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glCopyPixels(0, 0, -1, 1, GL_COLOR);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glCopyPixels(0, 0, 1, 1, GL_DEPTH);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glCopyPixels(0, 0, 1, 1, GL_STENCIL);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
}

TEST(StatePixelRect, HugeRectanglesStayBounded) {
  // A 2^30 x 2^30 image whose rows are 4 bytes apart: only the groups that
  // land on the 4 x 4 window are unpacked (16 bytes), in bounded time and
  // memory.
  TestContext t(4, 4);
  std::vector<GLubyte> img(4 * 4, 200);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 4);
  glWindowPos2i(0, 0);
  glDrawPixels(1 << 30, 1 << 30, GL_LUMINANCE, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.at(3, 3)[0], 200);
  // A huge zoom is bounded the same way.
  glPixelZoom(1e30f, 1e30f);
  glDrawPixels(4, 4, GL_LUMINANCE, GL_UNSIGNED_BYTE, img.data());
  glPixelZoom(-1e-30f, 1e-30f);
  glDrawPixels(4, 4, GL_LUMINANCE, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StatePixelRect, PushAttribSavesRasterPositionAndPixelModes) {
  TestContext t(4, 4);
  glWindowPos2i(1, 2);
  glPixelTransferf(GL_RED_SCALE, 2.0f);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelZoom(3.0f, 4.0f);
  const GLfloat map[2] = {0.5f, 1.0f};
  glPushAttrib(GL_CURRENT_BIT | GL_PIXEL_MODE_BIT);
  glWindowPos2i(3, 3);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelZoom(1.0f, 1.0f);
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, map);  // maps are not attribute state
  glPopAttrib();
  EXPECT_EQ(rasterPos()[0], 1.0f);
  EXPECT_EQ(state::apitest::getFloat(GL_RED_SCALE), 2.0f);
  EXPECT_EQ(getInt(GL_MAP_COLOR), 1);
  EXPECT_EQ(state::apitest::getFloat(GL_ZOOM_Y), 4.0f);
  EXPECT_EQ(getInt(GL_PIXEL_MAP_R_TO_R_SIZE), 2);
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glRasterPos2f(5, 5);  // invalid: GL_CURRENT_BIT is not saved here
  glPopAttrib();
  EXPECT_EQ(getInt(GL_CURRENT_RASTER_POSITION_VALID), 0);
}

}  // namespace
}  // namespace softgl
