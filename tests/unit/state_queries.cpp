// glGet* conversions (GL 1.5 §6.1.2) and the object queries, through the
// entry points.
#include <array>
#include <climits>
#include <cstring>
#include <string>

#include "state_queries_support.hpp"

namespace softgl::state {
namespace {

using apitest::error;
using apitest::getFloat;
using apitest::getInt;
using apitest::TestContext;

TEST(StateQueries, ColoursMapLinearlyOntoTheIntegerRange) {
  TestContext t;
  glColor4f(1.0f, -1.0f, 0.0f, 0.5f);
  GLint c[4] = {};
  glGetIntegerv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[0], INT_MAX);
  EXPECT_EQ(c[1], INT_MIN);
  EXPECT_EQ(c[2], 0);
  EXPECT_EQ(c[3], 1073741823);
  glClearColor(2.0f, 0.2f, 0, 0);  // clamped by glClearColor
  glGetIntegerv(GL_COLOR_CLEAR_VALUE, c);
  EXPECT_EQ(c[0], INT_MAX);
  EXPECT_EQ(c[1], 429496735);
  GLint range[2] = {};
  glDepthRange(0.0, 1.0);
  glGetIntegerv(GL_DEPTH_RANGE, range);
  EXPECT_EQ(range[0], 0);
  EXPECT_EQ(range[1], INT_MAX);
}

TEST(StateQueries, RealsRoundToTheNearestInteger) {
  TestContext t;
  glLineWidth(2.6f);
  EXPECT_EQ(getInt(GL_LINE_WIDTH), 3);
  glLineWidth(2.4f);
  EXPECT_EQ(getInt(GL_LINE_WIDTH), 2);
  glPointSize(1.5f);
  EXPECT_EQ(getInt(GL_POINT_SIZE), 2);
  glPolygonOffset(-1.5f, 1e20f);
  GLint v[2] = {};
  glGetIntegerv(GL_POLYGON_OFFSET_FACTOR, v);
  EXPECT_EQ(v[0], -2);
  glGetIntegerv(GL_POLYGON_OFFSET_UNITS, v);
  EXPECT_EQ(v[0], INT_MAX);  // clamped, not wrapped
}

TEST(StateQueries, BooleansFromAndToOtherTypes) {
  TestContext t;
  GLboolean b[4] = {};
  glGetBooleanv(GL_LINE_WIDTH, b);  // 1.0
  EXPECT_EQ(b[0], GL_TRUE);
  glGetBooleanv(GL_POLYGON_OFFSET_FACTOR, b);  // 0.0
  EXPECT_EQ(b[0], GL_FALSE);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glGetBooleanv(GL_COLOR_WRITEMASK, b);
  EXPECT_EQ(b[0], GL_TRUE);
  EXPECT_EQ(b[1], GL_FALSE);
  GLfloat f[4] = {};
  glGetFloatv(GL_COLOR_WRITEMASK, f);
  EXPECT_EQ(f[2], 1.0f);
  EXPECT_EQ(f[3], 0.0f);
  glEnable(GL_LIGHTING);
  EXPECT_EQ(getInt(GL_LIGHTING), 1);
  EXPECT_EQ(getFloat(GL_DEPTH_TEST), 0.0f);
  EXPECT_EQ(getFloat(GL_SHADE_MODEL), static_cast<float>(GL_SMOOTH));
}

TEST(StateQueries, MatricesAndStacks) {
  TestContext t;
  glTranslatef(1, 2, 3);
  std::array<GLdouble, 16> m{};
  glGetDoublev(GL_MODELVIEW_MATRIX, m.data());
  EXPECT_EQ(m[12], 1.0);  // column-major
  EXPECT_EQ(m[13], 2.0);
  EXPECT_EQ(m[14], 3.0);
  glGetDoublev(GL_TRANSPOSE_MODELVIEW_MATRIX, m.data());
  EXPECT_EQ(m[3], 1.0);
  EXPECT_EQ(m[7], 2.0);
  glPushMatrix();
  glPushMatrix();
  EXPECT_EQ(getInt(GL_MODELVIEW_STACK_DEPTH), 3);
  EXPECT_EQ(getInt(GL_PROJECTION_STACK_DEPTH), 1);
  glMatrixMode(GL_PROJECTION);
  EXPECT_EQ(getInt(GL_MATRIX_MODE), GL_PROJECTION);
  glScalef(2, 2, 2);
  GLint im[16] = {};
  glGetIntegerv(GL_PROJECTION_MATRIX, im);
  EXPECT_EQ(im[0], 2);
  EXPECT_EQ(im[15], 1);
  EXPECT_EQ(getInt(GL_MAX_MODELVIEW_STACK_DEPTH), 32);
  EXPECT_EQ(getInt(GL_TEXTURE_STACK_DEPTH), 1);
}

TEST(StateQueries, ViewportScissorPolygonMode) {
  TestContext t(16, 8);
  GLint v[4] = {};
  glGetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(v[2], 16);
  EXPECT_EQ(v[3], 8);
  glViewport(1, 2, 3, 4);
  glGetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(v[0], 1);
  EXPECT_EQ(v[3], 4);
  glScissor(5, 6, 7, 8);
  glGetIntegerv(GL_SCISSOR_BOX, v);
  EXPECT_EQ(v[0], 5);
  EXPECT_EQ(v[2], 7);
  glPolygonMode(GL_BACK, GL_LINE);
  glGetIntegerv(GL_POLYGON_MODE, v);
  EXPECT_EQ(v[0], GL_FILL);
  EXPECT_EQ(v[1], GL_LINE);
  GLint dims[2] = {};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  EXPECT_EQ(dims[0], 16384);
  EXPECT_EQ(dims[1], 16384);
}

TEST(StateQueries, ImplementationAndFramebufferValues) {
  TestContext t(4, 4, 16, 0);
  EXPECT_EQ(getInt(GL_SUBPIXEL_BITS), 8);
  EXPECT_EQ(getInt(GL_MAX_LIGHTS), 8);
  EXPECT_EQ(getInt(GL_MAX_CLIP_PLANES), 6);
  EXPECT_EQ(getInt(GL_RED_BITS), 8);
  EXPECT_EQ(getInt(GL_ALPHA_BITS), 8);
  EXPECT_EQ(getInt(GL_DEPTH_BITS), 16);
  EXPECT_EQ(getInt(GL_STENCIL_BITS), 0);
  EXPECT_EQ(getInt(GL_ACCUM_RED_BITS), 0);
  EXPECT_EQ(getInt(GL_RGBA_MODE), 1);
  EXPECT_EQ(getInt(GL_INDEX_MODE), 0);
  EXPECT_EQ(getInt(GL_DOUBLEBUFFER), 0);
  EXPECT_EQ(getInt(GL_STEREO), 0);
  GLfloat r[2] = {};
  glGetFloatv(GL_POINT_SIZE_RANGE, r);
  EXPECT_EQ(r[0], kMinPointSize);
  EXPECT_EQ(r[1], kMaxPointSize);
  glGetFloatv(GL_LINE_WIDTH_RANGE, r);
  EXPECT_EQ(r[1], kMaxLineWidth);
  EXPECT_EQ(getFloat(GL_LINE_WIDTH_GRANULARITY), kLineWidthGranularity);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateQueries, PixelStoreValues) {
  TestContext t;
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStoref(GL_UNPACK_ROW_LENGTH, 2.5f);  // rounds to 3
  glPixelStoref(GL_PACK_SWAP_BYTES, 0.5f);    // non-zero: true
  EXPECT_EQ(getInt(GL_PACK_ALIGNMENT), 8);
  EXPECT_EQ(getInt(GL_UNPACK_ALIGNMENT), 4);
  EXPECT_EQ(getInt(GL_UNPACK_ROW_LENGTH), 3);
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_PACK_SWAP_BYTES, &b);
  EXPECT_EQ(b, GL_TRUE);
  glPixelStorei(GL_PACK_ALIGNMENT, 3);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelStorei(GL_UNPACK_SKIP_ROWS, -1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glPixelStorei(GL_LINE_WIDTH, 1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(getInt(GL_PACK_ALIGNMENT), 8);
  EXPECT_EQ(getInt(GL_UNPACK_SKIP_ROWS), 0);
}

TEST(StateQueries, UnknownNamesAndBeginEnd) {
  TestContext t;
  GLint v[4] = {7, 7, 7, 7};
  glGetIntegerv(0x1234, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(v[0], 7);  // untouched
  glBegin(GL_POINTS);
  glGetIntegerv(GL_LINE_WIDTH, v);
  EXPECT_EQ(glIsEnabled(GL_LIGHTING), GL_FALSE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));  // GetError itself is refused here
  glEnd();
  EXPECT_EQ(v[0], 7);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));  // read once, then cleared
}

TEST(StateQueries, IsEnabled) {
  TestContext t;
  EXPECT_EQ(glIsEnabled(GL_CULL_FACE), GL_FALSE);
  glEnable(GL_CULL_FACE);
  EXPECT_EQ(glIsEnabled(GL_CULL_FACE), GL_TRUE);
  glEnable(GL_LIGHT3);
  EXPECT_EQ(glIsEnabled(GL_LIGHT3), GL_TRUE);
  glEnableClientState(GL_NORMAL_ARRAY);
  EXPECT_EQ(glIsEnabled(GL_NORMAL_ARRAY), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_DITHER), GL_TRUE);  // GL's initial value
  EXPECT_EQ(glIsEnabled(GL_LINE_WIDTH), GL_FALSE);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

TEST(StateQueries, Strings) {
  TestContext t;
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_VENDOR)), "softgl");
  EXPECT_STREQ(reinterpret_cast<const char*>(glGetString(GL_RENDERER)),
               "softgl software rasterizer");
  const std::string version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  EXPECT_EQ(version.rfind("1.5 softgl ", 0), 0u);
  // Only what works: the imaging subset and texture compression are not offered.
  const std::string ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  EXPECT_NE(ext.find("GL_ARB_vertex_buffer_object"), std::string::npos);
  EXPECT_EQ(ext.find("GL_ARB_imaging"), std::string::npos);
  EXPECT_EQ(ext.find("GL_ARB_texture_compression"), std::string::npos);
  EXPECT_EQ(glGetString(GL_LINE_WIDTH), nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

TEST(StateQueries, LightsInEyeCoordinates) {
  TestContext t;
  glTranslatef(0, 0, -5);
  const GLfloat pos[] = {1, 2, 3, 1};
  glLightfv(GL_LIGHT1, GL_POSITION, pos);
  glRotatef(90, 0, 0, 1);
  const GLfloat dir[] = {1, 0, 0};
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir);
  GLfloat v[4] = {};
  glGetLightfv(GL_LIGHT1, GL_POSITION, v);
  EXPECT_FLOAT_EQ(v[2], -2.0f);
  EXPECT_FLOAT_EQ(v[3], 1.0f);
  glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, v);
  EXPECT_NEAR(v[0], 0.0f, 1e-6f);
  EXPECT_NEAR(v[1], 1.0f, 1e-6f);
  GLint iv[4] = {};
  glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
  EXPECT_EQ(iv[0], INT_MAX);
  glGetLightiv(GL_LIGHT1, GL_SPOT_CUTOFF, iv);
  EXPECT_EQ(iv[0], 180);
  glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glGetLightfv(GL_LIGHT0, GL_SHININESS, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

TEST(StateQueries, Materials) {
  TestContext t;
  glMaterialf(GL_BACK, GL_SHININESS, 12.5f);
  GLfloat v[4] = {};
  glGetMaterialfv(GL_BACK, GL_SHININESS, v);
  EXPECT_EQ(v[0], 12.5f);
  glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
  EXPECT_EQ(v[0], 0.0f);
  GLint iv[4] = {};
  glGetMaterialiv(GL_FRONT, GL_AMBIENT, iv);
  EXPECT_EQ(iv[0], 429496735);  // 0.2
  glGetMaterialiv(GL_FRONT, GL_COLOR_INDEXES, iv);
  EXPECT_EQ(iv[0], 0);
  EXPECT_EQ(iv[1], 1);
  glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, v);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

TEST(StateQueries, ClipPlaneInEyeCoordinates) {
  TestContext t;
  glTranslatef(0, 0, 2);
  const GLdouble eq[] = {0, 0, 1, 0};
  glClipPlane(GL_CLIP_PLANE2, eq);
  GLdouble out[4] = {};
  glGetClipPlane(GL_CLIP_PLANE2, out);
  EXPECT_DOUBLE_EQ(out[2], 1.0);
  EXPECT_DOUBLE_EQ(out[3], -2.0);  // z_eye = z_obj + 2
  glGetClipPlane(GL_CLIP_PLANE0 + 6, out);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

TEST(StateQueries, PolygonStippleRoundTripWithPackState) {
  TestContext t;
  std::array<GLubyte, 128> in{};
  for (size_t i = 0; i < in.size(); ++i) in[i] = static_cast<GLubyte>(i * 37 + 1);
  glPolygonStipple(in.data());
  std::array<GLubyte, 128> out{};
  glGetPolygonStipple(out.data());
  EXPECT_EQ(in, out);
  // Skipping one row of 8-byte-aligned rows and 8 pixels, LSB first.
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_PACK_SKIP_ROWS, 1);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 8);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  std::array<GLubyte, 8 * 33> big{};
  big.fill(0xAA);
  glGetPolygonStipple(big.data());
  EXPECT_EQ(big[0], 0xAA);  // skipped row untouched
  EXPECT_EQ(big[8], 0xAA);  // skipped pixels untouched
  auto reversed = [](GLubyte b) {
    GLubyte r = 0;
    for (int i = 0; i < 8; ++i) r = static_cast<GLubyte>(r | (((b >> i) & 1) << (7 - i)));
    return r;
  };
  EXPECT_EQ(big[9], reversed(in[0]));
  EXPECT_EQ(big[12], reversed(in[3]));
  EXPECT_EQ(big[13], 0xAA);  // after the row's 32 pixels
  EXPECT_EQ(big[17], reversed(in[4]));
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace softgl::state
