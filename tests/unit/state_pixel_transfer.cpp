// glPixelTransfer, glPixelMap, glGetPixelMap and glPixelZoom through the entry
// points, their errors and queries, and the transfer on glReadPixels; the
// raster-layer transfer functions directly.
#include <array>
#include <vector>

#include "raster/framebuffer_access.hpp"
#include "raster/pixel_transfer.hpp"
#include "state_queries_support.hpp"

namespace softgl {
namespace {

using state::apitest::error;
using state::apitest::getFloat;
using state::apitest::getInt;
using state::apitest::TestContext;

TEST(StatePixelTransfer, InitialValuesAndQueries) {
  TestContext t;
  EXPECT_EQ(getFloat(GL_RED_SCALE), 1.0f);
  EXPECT_EQ(getFloat(GL_DEPTH_BIAS), 0.0f);
  EXPECT_EQ(getInt(GL_INDEX_SHIFT), 0);
  EXPECT_EQ(getInt(GL_MAP_COLOR), 0);
  EXPECT_EQ(getInt(GL_PIXEL_MAP_R_TO_R_SIZE), 1);
  EXPECT_EQ(getInt(GL_MAX_PIXEL_MAP_TABLE), 256);
  EXPECT_EQ(getFloat(GL_ZOOM_X), 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glPixelTransferi(GL_ALPHA_SCALE, 3);
  glPixelTransferf(GL_INDEX_SHIFT, 2.6f);  // integers round
  glPixelTransferi(GL_INDEX_OFFSET, -5);
  glPixelTransferf(GL_MAP_STENCIL, 0.5f);
  glPixelTransferf(GL_DEPTH_SCALE, -2.0f);
  glPixelZoom(-1.5f, 0.5f);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(getFloat(GL_GREEN_BIAS), 0.25f);
  EXPECT_EQ(getFloat(GL_ALPHA_SCALE), 3.0f);
  EXPECT_EQ(getInt(GL_INDEX_SHIFT), 3);
  EXPECT_EQ(getInt(GL_INDEX_OFFSET), -5);
  EXPECT_EQ(getInt(GL_MAP_STENCIL), 1);
  EXPECT_EQ(getFloat(GL_DEPTH_SCALE), -2.0f);
  EXPECT_EQ(getFloat(GL_ZOOM_X), -1.5f);
  EXPECT_EQ(getFloat(GL_ZOOM_Y), 0.5f);
}

TEST(StatePixelTransfer, Errors) {
  TestContext t;
  glPixelTransferf(GL_POST_COLOR_MATRIX_RED_SCALE, 2.0f);  // imaging subset: not supported
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glPixelTransferi(GL_TEXTURE_2D, 1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  const std::array<GLfloat, 512> v{};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, v.data());
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, v.data());
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, v.data());  // colour-indexed maps: any size
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, v.data());  // index-indexed maps: powers of two
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 6, v.data());
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelMapfv(GL_TEXTURE_2D, 4, v.data());
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  GLfloat out[4];
  glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I_SIZE, out);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(getInt(GL_PIXEL_MAP_R_TO_R_SIZE), 3);
  EXPECT_EQ(getInt(GL_PIXEL_MAP_I_TO_R_SIZE), 1);
  glBegin(GL_POINTS);
  glPixelTransferf(GL_RED_SCALE, 2.0f);
  glPixelZoom(2.0f, 2.0f);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(getFloat(GL_RED_SCALE), 1.0f);
}

TEST(StatePixelTransfer, MapsStoreAndReturnConvertedValues) {
  TestContext t;
  const GLfloat colors[4] = {-1.0f, 0.25f, 2.0f, 1.0f};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, colors);
  GLfloat f[4];
  glGetPixelMapfv(GL_PIXEL_MAP_I_TO_G, f);
  EXPECT_EQ((std::array<GLfloat, 4>{f[0], f[1], f[2], f[3]}),
            (std::array<GLfloat, 4>{0.0f, 0.25f, 1.0f, 1.0f}));  // colour maps clamp
  GLushort us[4];
  glGetPixelMapusv(GL_PIXEL_MAP_I_TO_G, us);
  EXPECT_EQ(us[1], 16384);  // 0.25 * 65535 rounded
  EXPECT_EQ(us[3], 65535);
  const GLuint idx[2] = {7, 0xFFFFFFFFu};
  glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 2, idx);
  GLuint u[2];
  glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S, u);
  EXPECT_EQ(u[0], 7u);
  const GLushort half[1] = {32768};
  glPixelMapusv(GL_PIXEL_MAP_A_TO_A, 1, half);
  glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, f);
  EXPECT_FLOAT_EQ(f[0], 32768.0f / 65535.0f);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StatePixelTransfer, MapsCompileIntoListsWithTheirValues) {
  TestContext t;
  GLfloat v[2] = {0.5f, 0.75f};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, v);
  glPixelTransferf(GL_BLUE_SCALE, 4.0f);
  glEndList();
  v[0] = 0.0f;  // the list keeps the values of compile time
  EXPECT_EQ(getInt(GL_PIXEL_MAP_B_TO_B_SIZE), 1);
  glCallList(list);
  GLfloat out[2];
  glGetPixelMapfv(GL_PIXEL_MAP_B_TO_B, out);
  EXPECT_EQ(out[0], 0.5f);
  EXPECT_EQ(out[1], 0.75f);
  EXPECT_EQ(getFloat(GL_BLUE_SCALE), 4.0f);
}

TEST(RasterPixelTransfer, ScaleBiasThenColourMaps) {
  raster::PixelTransfer x;
  x.scale = {2.0f, 1.0f, 1.0f, 0.5f};
  x.bias = {0.0f, 0.25f, 0.0f, 0.0f};
  std::vector<float> rgba = {0.25f, 0.5f, 1.0f, 1.0f};
  raster::transferColor(x, rgba.data(), 1);
  EXPECT_EQ(rgba, (std::vector<float>{0.5f, 0.75f, 1.0f, 0.5f}));
  x.mapColor = true;
  x.maps[static_cast<size_t>(raster::PixelMapId::RToR)] = {0.0f, 0.1f, 0.2f, 0.3f, 0.4f};
  rgba = {0.3f, 0.5f, -4.0f, 0.25f};  // R: 0.6 * 4 = 2.4 -> entry 2
  raster::transferColor(x, rgba.data(), 1);
  EXPECT_FLOAT_EQ(rgba[0], 0.2f);
  EXPECT_FLOAT_EQ(rgba[1], 0.0f);  // the other maps are the initial {0}
  EXPECT_FALSE(x.colorIsIdentity());
  EXPECT_TRUE(raster::PixelTransfer{}.colorIsIdentity());
}

TEST(RasterPixelTransfer, IndexShiftOffsetAndStencilMap) {
  raster::PixelTransfer x;
  x.indexShift = 2;
  x.indexOffset = 1;
  std::vector<uint32_t> idx = {1, 3};
  raster::transferIndex(x, true, idx.data(), idx.size());
  EXPECT_EQ(idx, (std::vector<uint32_t>{5, 13}));
  x.indexShift = -1;
  x.indexOffset = 0;
  idx = {7, 0xFFFFFFFEu};  // -2 >> 1 = -1
  raster::transferIndex(x, true, idx.data(), idx.size());
  EXPECT_EQ(idx, (std::vector<uint32_t>{3, 0xFFFFFFFFu}));
  x.indexShift = 0;
  x.mapStencil = true;
  x.maps[static_cast<size_t>(raster::PixelMapId::SToS)] = {10, 11, 12, 13};
  idx = {6, 1};  // masked by 3
  raster::transferIndex(x, true, idx.data(), idx.size());
  EXPECT_EQ(idx, (std::vector<uint32_t>{12, 11}));
  // Colour indices in RGBA: through the I_TO_* maps.
  x.maps[static_cast<size_t>(raster::PixelMapId::IToR)] = {0.0f, 1.0f};
  std::vector<float> rgba(8);
  const std::vector<uint32_t> ci = {3, 4};
  raster::indexToRgba(x, ci.data(), 2, rgba.data());
  EXPECT_EQ(rgba, (std::vector<float>{1, 0, 0, 0, 0, 0, 0, 0}));
}

TEST(StatePixelTransfer, ReadPixelsAppliesTransfer) {
  TestContext t(2, 1);
  raster::writeColor(t.fb, 0, 0, {0.2f, 0.4f, 0.6f, 1.0f});
  raster::writeColor(t.fb, 1, 0, {1.0f, 1.0f, 1.0f, 1.0f});
  glPixelTransferf(GL_RED_SCALE, 2.0f);
  glPixelTransferf(GL_BLUE_BIAS, -0.5f);
  std::array<GLubyte, 8> out{};
  glReadPixels(0, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(out[0], 102);  // 0.2 (51/255) * 2
  EXPECT_EQ(out[2], 26);   // 153/255 - 0.5 = 0.1 -> 25.5 rounded half up
  EXPECT_EQ(out[4], 255);  // clamped
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_BLUE_BIAS, 0.0f);
  // Luminance: R + G + B of the transferred colour, clamped.
  std::array<GLubyte, 2> lum{};
  glReadPixels(0, 0, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum.data());
  EXPECT_EQ(lum[0], 255);  // (51 + 102 + 153) / 255 > 1
  glPixelTransferf(GL_GREEN_SCALE, 0.0f);
  glPixelTransferf(GL_BLUE_SCALE, 0.0f);
  glReadPixels(0, 0, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum.data());
  EXPECT_EQ(lum[0], 51);
  // Depth: scale and bias, then clamped.
  glClearDepth(0.5);
  glClear(GL_DEPTH_BUFFER_BIT);
  glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.125f);
  std::array<GLfloat, 2> z{};
  glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z.data());
  EXPECT_NEAR(z[0], 0.375f, 1e-6);
  glPixelTransferf(GL_DEPTH_BIAS, 2.0f);
  glReadPixels(0, 0, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z.data());
  EXPECT_EQ(z[0], 1.0f);
  // Stencil: shift, offset and the S_TO_S map.
  glClearStencil(3);
  glClear(GL_STENCIL_BUFFER_BIT);
  glPixelTransferi(GL_INDEX_SHIFT, 1);
  glPixelTransferi(GL_INDEX_OFFSET, 1);
  std::array<GLubyte, 2> s{};
  glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s.data());
  EXPECT_EQ(s[0], 7);
  const GLuint map[8] = {0, 10, 20, 30, 40, 50, 60, 70};
  glPixelMapuiv(GL_PIXEL_MAP_S_TO_S, 8, map);
  glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
  glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s.data());
  EXPECT_EQ(s[0], 70);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace softgl
