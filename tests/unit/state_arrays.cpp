// Vertex arrays through the entry points (GL 1.5 §2.8): pointer state and
// its errors, interleaved formats, and draws with strides and indices.
#include <array>
#include <vector>

#include "state_queries_support.hpp"

namespace softgl::state {
namespace {

using apitest::error;
using apitest::getInt;
using apitest::ndc;
using apitest::TestContext;

TEST(StateArrays, PointerStateAndDefaults) {
  TestContext t;
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), 4);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(getInt(GL_COLOR_ARRAY_SIZE), 4);
  EXPECT_EQ(getInt(GL_NORMAL_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(getInt(GL_INDEX_ARRAY_TYPE), GL_FLOAT);
  const GLshort data[8] = {};
  glVertexPointer(3, GL_SHORT, 12, data);
  glColorPointer(3, GL_UNSIGNED_BYTE, 5, data);
  glNormalPointer(GL_BYTE, 3, data);
  glEdgeFlagPointer(7, data);
  glIndexPointer(GL_SHORT, 2, data);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), 3);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_TYPE), GL_SHORT);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_STRIDE), 12);
  EXPECT_EQ(getInt(GL_COLOR_ARRAY_SIZE), 3);
  EXPECT_EQ(getInt(GL_COLOR_ARRAY_STRIDE), 5);
  EXPECT_EQ(getInt(GL_NORMAL_ARRAY_TYPE), GL_BYTE);
  EXPECT_EQ(getInt(GL_EDGE_FLAG_ARRAY_STRIDE), 7);
  EXPECT_EQ(getInt(GL_INDEX_ARRAY_TYPE), GL_SHORT);
  void* p = nullptr;
  glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
  EXPECT_EQ(p, static_cast<const void*>(data));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateArrays, TexCoordArraysFollowTheClientActiveUnit) {
  TestContext t;
  const GLfloat a[4] = {}, b[4] = {};
  glTexCoordPointer(2, GL_FLOAT, 0, a);
  glClientActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(getInt(GL_CLIENT_ACTIVE_TEXTURE), GL_TEXTURE1);
  EXPECT_EQ(getInt(GL_TEXTURE_COORD_ARRAY_SIZE), 4);
  glTexCoordPointer(1, GL_INT, 4, b);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), GL_TRUE);
  glClientActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), GL_FALSE);
  EXPECT_EQ(getInt(GL_TEXTURE_COORD_ARRAY_SIZE), 2);
  void* p = nullptr;
  glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
  EXPECT_EQ(p, static_cast<const void*>(a));
  glClientActiveTexture(GL_TEXTURE0 + 4);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(getInt(GL_CLIENT_ACTIVE_TEXTURE), GL_TEXTURE0);
}

struct InterleavedCase {
  GLenum format;
  int tex, color;
  GLenum colorType;
  bool normal;
  int vertex;
  int colorOffset, normalOffset, vertexOffset, stride;  // bytes
};

TEST(StateArrays, InterleavedArraysSetsAllFourteenFormats) {
  TestContext t;
  constexpr int f = 4;
  const InterleavedCase cases[] = {
      {GL_V2F, 0, 0, 0, false, 2, 0, 0, 0, 2 * f},
      {GL_V3F, 0, 0, 0, false, 3, 0, 0, 0, 3 * f},
      {GL_C4UB_V2F, 0, 4, GL_UNSIGNED_BYTE, false, 2, 0, 0, 4, 4 + 2 * f},
      {GL_C4UB_V3F, 0, 4, GL_UNSIGNED_BYTE, false, 3, 0, 0, 4, 4 + 3 * f},
      {GL_C3F_V3F, 0, 3, GL_FLOAT, false, 3, 0, 0, 3 * f, 6 * f},
      {GL_N3F_V3F, 0, 0, 0, true, 3, 0, 0, 3 * f, 6 * f},
      {GL_C4F_N3F_V3F, 0, 4, GL_FLOAT, true, 3, 0, 4 * f, 7 * f, 10 * f},
      {GL_T2F_V3F, 2, 0, 0, false, 3, 0, 0, 2 * f, 5 * f},
      {GL_T4F_V4F, 4, 0, 0, false, 4, 0, 0, 4 * f, 8 * f},
      {GL_T2F_C4UB_V3F, 2, 4, GL_UNSIGNED_BYTE, false, 3, 2 * f, 0, 4 + 2 * f, 4 + 5 * f},
      {GL_T2F_C3F_V3F, 2, 3, GL_FLOAT, false, 3, 2 * f, 0, 5 * f, 8 * f},
      {GL_T2F_N3F_V3F, 2, 0, 0, true, 3, 0, 2 * f, 5 * f, 8 * f},
      {GL_T2F_C4F_N3F_V3F, 2, 4, GL_FLOAT, true, 3, 2 * f, 6 * f, 9 * f, 12 * f},
      {GL_T4F_C4F_N3F_V4F, 4, 4, GL_FLOAT, true, 4, 4 * f, 8 * f, 11 * f, 15 * f},
  };
  static uint8_t buffer[64];
  for (const InterleavedCase& c : cases) {
    SCOPED_TRACE(::testing::Message() << "format 0x" << std::hex << c.format);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glEnableClientState(GL_INDEX_ARRAY);
    glInterleavedArrays(c.format, 0, buffer);
    ASSERT_EQ(error(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(glIsEnabled(GL_EDGE_FLAG_ARRAY), GL_FALSE);
    EXPECT_EQ(glIsEnabled(GL_INDEX_ARRAY), GL_FALSE);
    EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GL_TRUE);
    EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), c.vertex);
    EXPECT_EQ(getInt(GL_VERTEX_ARRAY_STRIDE), c.stride);
    void* p = nullptr;
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    EXPECT_EQ(p, buffer + c.vertexOffset);
    EXPECT_EQ(glIsEnabled(GL_TEXTURE_COORD_ARRAY), c.tex != 0);
    if (c.tex) {
      EXPECT_EQ(getInt(GL_TEXTURE_COORD_ARRAY_SIZE), c.tex);
      glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
      EXPECT_EQ(p, buffer);
    }
    EXPECT_EQ(glIsEnabled(GL_COLOR_ARRAY), c.color != 0);
    if (c.color) {
      EXPECT_EQ(getInt(GL_COLOR_ARRAY_SIZE), c.color);
      EXPECT_EQ(getInt(GL_COLOR_ARRAY_TYPE), static_cast<GLint>(c.colorType));
      EXPECT_EQ(getInt(GL_COLOR_ARRAY_STRIDE), c.stride);
      glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
      EXPECT_EQ(p, buffer + c.colorOffset);
    }
    EXPECT_EQ(glIsEnabled(GL_NORMAL_ARRAY), c.normal);
    if (c.normal) {
      glGetPointerv(GL_NORMAL_ARRAY_POINTER, &p);
      EXPECT_EQ(p, buffer + c.normalOffset);
    }
  }
  glInterleavedArrays(GL_V3F, 20, buffer);  // an explicit stride is kept
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_STRIDE), 20);
  glInterleavedArrays(GL_RGBA, 0, buffer);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glInterleavedArrays(GL_V2F, -4, buffer);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_STRIDE), 20);
}

// Points at pixel centres of a 4x4 viewport, coloured from an interleaved
// C4UB_V3F array with padding in the stride.
struct ColoredPoint {
  GLubyte rgba[4];
  GLfloat xyz[3];
  GLfloat pad;
};

TEST(StateArrays, DrawArraysWithStrideAndInterleavedData) {
  TestContext t(4, 4);
  const ColoredPoint pts[] = {
      {{255, 0, 0, 255}, {ndc(0, 4), ndc(0, 4), 0}, 0},
      {{0, 255, 0, 255}, {ndc(1, 4), ndc(2, 4), 0}, 0},
      {{0, 0, 255, 255}, {ndc(3, 4), ndc(3, 4), 0}, 0},
  };
  glInterleavedArrays(GL_C4UB_V3F, sizeof(ColoredPoint), pts);
  glColor4f(0.25f, 0.25f, 0.25f, 0.25f);
  glDrawArrays(GL_POINTS, 1, 2);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.at(0, 0)[0], 0);  // first = 1 skips it
  EXPECT_EQ(t.at(1, 2)[1], 255);
  EXPECT_EQ(t.at(3, 3)[2], 255);
  // As Mesa: the draw leaves the current colour as it was.
  std::array<float, 4> c{};
  glGetFloatv(GL_CURRENT_COLOR, c.data());
  EXPECT_EQ(c[0], 0.25f);
}

TEST(StateArrays, DrawElementsWithEveryIndexType) {
  TestContext t(4, 4);
  const GLshort verts[] = {0, 0, 1, 1, 2, 2, 3, 3};  // window coordinates via glOrtho
  glMatrixMode(GL_PROJECTION);
  glOrtho(-0.5, 3.5, -0.5, 3.5, -1, 1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_SHORT, 0, verts);
  const GLubyte ub[] = {0};
  const GLushort us[] = {1};
  const GLuint ui[] = {3};
  glColor3f(1, 0, 0);
  glDrawElements(GL_POINTS, 1, GL_UNSIGNED_BYTE, ub);
  glColor3f(0, 1, 0);
  glDrawElements(GL_POINTS, 1, GL_UNSIGNED_SHORT, us);
  glColor3f(0, 0, 1);
  glDrawRangeElements(GL_POINTS, 3, 3, 1, GL_UNSIGNED_INT, ui);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.at(0, 0)[0], 255);
  EXPECT_EQ(t.at(1, 1)[1], 255);
  EXPECT_EQ(t.at(2, 2)[2], 0);
  EXPECT_EQ(t.at(3, 3)[2], 255);
  glDrawElements(GL_POINTS, 1, GL_INT, ui);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glDrawRangeElements(GL_POINTS, 3, 2, 1, GL_UNSIGNED_INT, ui);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
}

TEST(StateArrays, ArrayElementSetsCurrentValuesWithNormalization) {
  TestContext t;
  const GLubyte colors[] = {0, 0, 0, 0, 255, 0, 51, 255};
  const GLshort normals[] = {0, 0, 0, 32767, -32768, 0};
  const GLdouble tex[] = {0, 0, 0.5, 2.0};
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  glNormalPointer(GL_SHORT, 0, normals);
  glTexCoordPointer(2, GL_DOUBLE, 0, tex);
  glArrayElement(1);  // no vertex array: only the current values change
  std::array<float, 4> c{};
  glGetFloatv(GL_CURRENT_COLOR, c.data());
  EXPECT_FLOAT_EQ(c[0], 1.0f);
  EXPECT_FLOAT_EQ(c[2], 0.2f);
  glGetFloatv(GL_CURRENT_NORMAL, c.data());
  EXPECT_FLOAT_EQ(c[0], 1.0f);  // (2c + 1) / (2^16 - 1)
  EXPECT_FLOAT_EQ(c[1], -1.0f);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, c.data());
  EXPECT_EQ(c[0], 0.5f);
  EXPECT_EQ(c[1], 2.0f);
  EXPECT_EQ(c[2], 0.0f);
  EXPECT_EQ(c[3], 1.0f);
}

TEST(StateArrays, DrawErrorsLeaveNothingDrawn) {
  TestContext t(4, 4);
  const GLfloat v[] = {ndc(1, 4), ndc(1, 4)};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glDrawArrays(GL_POLYGON + 1, 0, 1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glDrawArrays(GL_POINTS, 0, -1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glDrawElements(GL_POINTS, -1, GL_UNSIGNED_BYTE, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glBegin(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, 1);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(t.at(1, 1)[0], 0);
  glDrawArrays(GL_POINTS, 0, 1);
  EXPECT_EQ(t.at(1, 1)[0], 255);
}

TEST(StateArrays, PointerErrorsKeepState) {
  TestContext t;
  const GLfloat v[4] = {};
  glVertexPointer(1, GL_FLOAT, 0, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glVertexPointer(2, GL_UNSIGNED_BYTE, 0, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glVertexPointer(2, GL_FLOAT, -1, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glColorPointer(2, GL_FLOAT, 0, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glTexCoordPointer(5, GL_FLOAT, 0, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glNormalPointer(GL_UNSIGNED_BYTE, 0, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glIndexPointer(GL_BYTE, 0, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glEnableClientState(GL_LIGHTING);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), 4);
  EXPECT_EQ(getInt(GL_COLOR_ARRAY_SIZE), 4);
  void* p = &t;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  EXPECT_EQ(p, nullptr);
}

}  // namespace
}  // namespace softgl::state
