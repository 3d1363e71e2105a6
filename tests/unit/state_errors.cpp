// The error table: every entry point given a bad enum, value or operation
// sets the error GL 1.5 specifies and leaves all queried state unchanged.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "state_queries_support.hpp"

namespace softgl::state {
namespace {

using apitest::TestContext;

// State that each row must leave as it was: every glGet value below, the
// lights, materials, clip planes and the list names 1..8.
constexpr GLenum kSnapshotNames[] = {GL_CURRENT_COLOR,
                                     GL_CURRENT_NORMAL,
                                     GL_CURRENT_TEXTURE_COORDS,
                                     GL_EDGE_FLAG,
                                     GL_MATRIX_MODE,
                                     GL_MODELVIEW_MATRIX,
                                     GL_PROJECTION_MATRIX,
                                     GL_TEXTURE_MATRIX,
                                     GL_MODELVIEW_STACK_DEPTH,
                                     GL_PROJECTION_STACK_DEPTH,
                                     GL_VIEWPORT,
                                     GL_DEPTH_RANGE,
                                     GL_NORMALIZE,
                                     GL_RESCALE_NORMAL,
                                     GL_SHADE_MODEL,
                                     GL_LIGHTING,
                                     GL_COLOR_MATERIAL,
                                     GL_COLOR_MATERIAL_FACE,
                                     GL_COLOR_MATERIAL_PARAMETER,
                                     GL_LIGHT_MODEL_AMBIENT,
                                     GL_LIGHT_MODEL_LOCAL_VIEWER,
                                     GL_LIGHT_MODEL_TWO_SIDE,
                                     GL_LIGHT_MODEL_COLOR_CONTROL,
                                     GL_LIGHT0,
                                     GL_POINT_SIZE,
                                     GL_LINE_WIDTH,
                                     GL_LINE_STIPPLE_PATTERN,
                                     GL_LINE_STIPPLE_REPEAT,
                                     GL_CULL_FACE,
                                     GL_CULL_FACE_MODE,
                                     GL_FRONT_FACE,
                                     GL_POLYGON_MODE,
                                     GL_POLYGON_OFFSET_FACTOR,
                                     GL_POLYGON_OFFSET_UNITS,
                                     GL_SCISSOR_TEST,
                                     GL_SCISSOR_BOX,
                                     GL_DEPTH_TEST,
                                     GL_DEPTH_FUNC,
                                     GL_DEPTH_WRITEMASK,
                                     GL_COLOR_WRITEMASK,
                                     GL_COLOR_CLEAR_VALUE,
                                     GL_DEPTH_CLEAR_VALUE,
                                     GL_STENCIL_CLEAR_VALUE,
                                     GL_DRAW_BUFFER,
                                     GL_READ_BUFFER,
                                     GL_PERSPECTIVE_CORRECTION_HINT,
                                     GL_FOG_HINT,
                                     GL_CLIENT_ACTIVE_TEXTURE,
                                     GL_VERTEX_ARRAY,
                                     GL_VERTEX_ARRAY_SIZE,
                                     GL_VERTEX_ARRAY_TYPE,
                                     GL_VERTEX_ARRAY_STRIDE,
                                     GL_NORMAL_ARRAY_TYPE,
                                     GL_COLOR_ARRAY_SIZE,
                                     GL_COLOR_ARRAY_TYPE,
                                     GL_TEXTURE_COORD_ARRAY_SIZE,
                                     GL_INDEX_ARRAY_TYPE,
                                     GL_EDGE_FLAG_ARRAY_STRIDE,
                                     GL_LIST_BASE,
                                     GL_LIST_INDEX,
                                     GL_LIST_MODE,
                                     GL_PACK_ALIGNMENT,
                                     GL_PACK_ROW_LENGTH,
                                     GL_PACK_SKIP_ROWS,
                                     GL_PACK_SWAP_BYTES,
                                     GL_UNPACK_ALIGNMENT,
                                     GL_UNPACK_LSB_FIRST};

std::vector<double> snapshot() {
  std::vector<double> s;
  for (const GLenum pname : kSnapshotNames) {
    GLdouble v[16];
    std::fill(std::begin(v), std::end(v), -12345.0);
    glGetDoublev(pname, v);
    s.insert(s.end(), std::begin(v), std::end(v));
  }
  for (GLenum light = GL_LIGHT0; light < GL_LIGHT0 + 8; ++light) {
    for (const GLenum p : {GL_AMBIENT, GL_DIFFUSE, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                           GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION}) {
      GLfloat v[4] = {};
      glGetLightfv(light, p, v);
      s.insert(s.end(), std::begin(v), std::end(v));
    }
  }
  for (const GLenum face : {GL_FRONT, GL_BACK}) {
    for (const GLenum p : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS}) {
      GLfloat v[4] = {};
      glGetMaterialfv(face, p, v);
      s.insert(s.end(), std::begin(v), std::end(v));
    }
  }
  for (GLenum plane = GL_CLIP_PLANE0; plane < GL_CLIP_PLANE0 + 6; ++plane) {
    GLdouble v[4] = {};
    glGetClipPlane(plane, v);
    s.insert(s.end(), std::begin(v), std::end(v));
  }
  for (GLuint n = 1; n <= 8; ++n) s.push_back(glIsList(n));
  return s;
}

struct ErrorRow {
  std::string name;
  GLenum expected;
  std::function<void()> call;
  bool betweenBeginEnd = false;
  std::function<void()> setup = [] {};
};

ErrorRow inBeginEnd(std::string name, std::function<void()> call) {
  return {std::move(name), GL_INVALID_OPERATION, std::move(call), true};
}

const GLfloat kFour[4] = {0, 0, 0, 0};
GLubyte gScratch[4096];

std::vector<ErrorRow> rows() {
  const GLenum E = GL_INVALID_ENUM, V = GL_INVALID_VALUE, O = GL_INVALID_OPERATION;
  return {
      // Vertex input and transform (core state).
      {"Begin bad mode", E, [] { glBegin(GL_POLYGON + 1); }},
      inBeginEnd("Begin nested", [] { glBegin(GL_POINTS); }),
      {"End outside", O, [] { glEnd(); }},
      {"MatrixMode bad", E, [] { glMatrixMode(GL_COLOR); }},
      {"PopMatrix underflow", GL_STACK_UNDERFLOW, [] { glPopMatrix(); }},
      {"PushMatrix overflow", GL_STACK_OVERFLOW, [] { glPushMatrix(); }, false,
       [] {
         for (int i = 0; i < 31; ++i) glPushMatrix();
       }},
      inBeginEnd("LoadIdentity", [] { glLoadIdentity(); }),
      inBeginEnd("Translatef", [] { glTranslatef(1, 0, 0); }),
      inBeginEnd("PushMatrix", [] { glPushMatrix(); }),
      {"Frustum left == right", V, [] { glFrustum(1, 1, -1, 1, 1, 10); }},
      {"Frustum near <= 0", V, [] { glFrustum(-1, 1, -1, 1, 0, 10); }},
      {"Ortho near == far", V, [] { glOrtho(-1, 1, -1, 1, 2, 2); }},
      {"Viewport negative", V, [] { glViewport(0, 0, -1, 4); }},
      inBeginEnd("Viewport", [] { glViewport(0, 0, 1, 1); }),
      inBeginEnd("DepthRange", [] { glDepthRange(0, 0.5); }),
      {"ClipPlane bad", E,
       [] {
         const GLdouble eq[4] = {1, 0, 0, 0};
         glClipPlane(GL_CLIP_PLANE0 + 6, eq);
       }},
      // Lighting.
      {"Light bad light", E, [] { glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1); }},
      {"Light bad pname", E, [] { glLightf(GL_LIGHT0, GL_SHININESS, 1); }},
      {"Light exponent > 128", V, [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129); }},
      {"Light cutoff 100", V, [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100); }},
      {"Light attenuation < 0", V, [] { glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -1); }},
      {"Lightf vector pname", E, [] { glLightf(GL_LIGHT0, GL_POSITION, 1); }},
      inBeginEnd("Lightfv", [] { glLightfv(GL_LIGHT0, GL_AMBIENT, kFour); }),
      {"LightModel bad pname", E, [] { glLightModeli(GL_SHININESS, 1); }},
      {"LightModel bad control", E, [] { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FILL); }},
      {"Material bad face", E, [] { glMaterialf(GL_LEFT, GL_SHININESS, 1); }},
      {"Material shininess > 128", V, [] { glMaterialf(GL_FRONT, GL_SHININESS, 129); }},
      {"Material bad pname", E, [] { glMaterialf(GL_FRONT, GL_SPOT_CUTOFF, 1); }},
      {"ColorMaterial bad mode", E, [] { glColorMaterial(GL_FRONT, GL_SHININESS); }},
      {"ColorMaterial bad face", E, [] { glColorMaterial(GL_LEFT, GL_AMBIENT); }},
      {"ShadeModel bad", E, [] { glShadeModel(GL_FILL); }},
      inBeginEnd("ShadeModel", [] { glShadeModel(GL_FLAT); }),
      // Rasterization and fragments.
      {"PointSize 0", V, [] { glPointSize(0); }},
      {"LineWidth negative", V, [] { glLineWidth(-1); }},
      inBeginEnd("LineStipple", [] { glLineStipple(2, 0xF0F0); }),
      {"PolygonMode bad face", E, [] { glPolygonMode(GL_LEFT, GL_LINE); }},
      {"PolygonMode bad mode", E, [] { glPolygonMode(GL_FRONT, GL_FRONT); }},
      inBeginEnd("PolygonOffset", [] { glPolygonOffset(1, 1); }),
      {"CullFace bad", E, [] { glCullFace(GL_CW); }},
      {"FrontFace bad", E, [] { glFrontFace(GL_FRONT); }},
      {"Scissor negative", V, [] { glScissor(0, 0, 2, -2); }},
      {"DepthFunc bad", E, [] { glDepthFunc(GL_FRONT); }},
      inBeginEnd("DepthMask", [] { glDepthMask(GL_FALSE); }),
      inBeginEnd("ColorMask", [] { glColorMask(0, 0, 0, 0); }),
      inBeginEnd("ClearColor", [] { glClearColor(1, 1, 1, 1); }),
      {"Clear bad bit", V, [] { glClear(0x80000000u); }},
      inBeginEnd("Clear", [] { glClear(GL_COLOR_BUFFER_BIT); }),
      {"DrawBuffer bad", E, [] { glDrawBuffer(GL_LINE); }},
      {"ReadBuffer bad", E, [] { glReadBuffer(GL_LINE); }},
      {"Enable bad", E, [] { glEnable(GL_LINE_WIDTH); }},
      {"Disable bad", E, [] { glDisable(GL_LINE_WIDTH); }},
      inBeginEnd("Enable", [] { glEnable(GL_LIGHTING); }),
      {"Hint bad target", E, [] { glHint(GL_LINE_WIDTH, GL_NICEST); }},
      {"Hint bad mode", E, [] { glHint(GL_FOG_HINT, GL_LINE); }},
      inBeginEnd("Flush", [] { glFlush(); }),
      inBeginEnd("Finish", [] { glFinish(); }),
      inBeginEnd("Rectf", [] { glRectf(0, 0, 1, 1); }),
      // Display lists.
      {"NewList name 0", V, [] { glNewList(0, GL_COMPILE); }},
      {"NewList bad mode", E, [] { glNewList(1, GL_RENDER); }},
      inBeginEnd("NewList", [] { glNewList(1, GL_COMPILE); }),
      {"EndList not compiling", O, [] { glEndList(); }},
      {"CallLists n < 0", V, [] { glCallLists(-1, GL_UNSIGNED_BYTE, gScratch); }},
      {"CallLists bad type", E, [] { glCallLists(1, GL_DOUBLE, gScratch); }},
      {"GenLists negative", V, [] { glGenLists(-1); }},
      inBeginEnd("GenLists", [] { glGenLists(1); }),
      {"DeleteLists negative", V, [] { glDeleteLists(1, -1); }, false,
       [] {
         glNewList(1, GL_COMPILE);
         glEndList();
       }},
      inBeginEnd("DeleteLists", [] { glDeleteLists(1, 1); }),
      inBeginEnd("ListBase", [] { glListBase(3); }),
      inBeginEnd("IsList", [] { glIsList(1); }),
      // Vertex arrays.
      {"VertexPointer size 1", V, [] { glVertexPointer(1, GL_FLOAT, 0, kFour); }},
      {"VertexPointer bad type", E, [] { glVertexPointer(2, GL_BYTE, 0, kFour); }},
      {"VertexPointer stride < 0", V, [] { glVertexPointer(2, GL_FLOAT, -4, kFour); }},
      {"ColorPointer size 2", V, [] { glColorPointer(2, GL_FLOAT, 0, kFour); }},
      {"ColorPointer bad type", E, [] { glColorPointer(4, GL_BITMAP, 0, kFour); }},
      {"NormalPointer bad type", E, [] { glNormalPointer(GL_UNSIGNED_INT, 0, kFour); }},
      {"TexCoordPointer size 0", V, [] { glTexCoordPointer(0, GL_FLOAT, 0, kFour); }},
      {"TexCoordPointer bad type", E, [] { glTexCoordPointer(2, GL_BYTE, 0, kFour); }},
      {"IndexPointer bad type", E, [] { glIndexPointer(GL_UNSIGNED_SHORT, 0, kFour); }},
      {"EdgeFlagPointer stride < 0", V, [] { glEdgeFlagPointer(-1, kFour); }},
      inBeginEnd("VertexPointer", [] { glVertexPointer(2, GL_FLOAT, 0, kFour); }),
      {"EnableClientState bad", E, [] { glEnableClientState(GL_LIGHTING); }},
      {"DisableClientState bad", E, [] { glDisableClientState(GL_LIGHTING); }},
      inBeginEnd("EnableClientState", [] { glEnableClientState(GL_VERTEX_ARRAY); }),
      {"ClientActiveTexture bad", E, [] { glClientActiveTexture(GL_TEXTURE0 + 4); }},
      {"InterleavedArrays bad", E, [] { glInterleavedArrays(GL_RGB, 0, kFour); }},
      {"InterleavedArrays stride < 0", V, [] { glInterleavedArrays(GL_V2F, -1, kFour); }},
      inBeginEnd("InterleavedArrays", [] { glInterleavedArrays(GL_V2F, 0, kFour); }),
      {"GetPointerv bad", E,
       [] {
         void* p = nullptr;
         glGetPointerv(GL_VERTEX_ARRAY, &p);
       }},
      {"DrawArrays bad mode", E, [] { glDrawArrays(GL_POLYGON + 1, 0, 1); }},
      {"DrawArrays count < 0", V, [] { glDrawArrays(GL_POINTS, 0, -1); }},
      inBeginEnd("DrawArrays", [] { glDrawArrays(GL_POINTS, 0, 1); }),
      {"DrawElements bad type", E, [] { glDrawElements(GL_POINTS, 1, GL_SHORT, gScratch); }},
      {"DrawElements bad mode", E,
       [] { glDrawElements(GL_POLYGON + 1, 1, GL_UNSIGNED_BYTE, gScratch); }},
      {"DrawElements count < 0", V,
       [] { glDrawElements(GL_POINTS, -1, GL_UNSIGNED_BYTE, gScratch); }},
      {"DrawRangeElements end < start", V,
       [] { glDrawRangeElements(GL_POINTS, 2, 1, 1, GL_UNSIGNED_BYTE, gScratch); }},
      // Pixel store and readback.
      {"PixelStorei bad pname", E, [] { glPixelStorei(GL_LINE_WIDTH, 1); }},
      {"PixelStorei alignment 3", V, [] { glPixelStorei(GL_PACK_ALIGNMENT, 3); }},
      {"PixelStorei row length < 0", V, [] { glPixelStorei(GL_PACK_ROW_LENGTH, -1); }},
      {"PixelStoref skip < 0", V, [] { glPixelStoref(GL_UNPACK_SKIP_PIXELS, -0.7f); }},
      inBeginEnd("PixelStorei", [] { glPixelStorei(GL_PACK_ALIGNMENT, 1); }),
      {"ReadPixels width < 0", V,
       [] { glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, gScratch); }},
      {"ReadPixels bad format", E,
       [] { glReadPixels(0, 0, 1, 1, GL_LIGHTING, GL_UNSIGNED_BYTE, gScratch); }},
      {"ReadPixels bad type", E, [] { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_DOUBLE, gScratch); }},
      {"ReadPixels colour index", O,
       [] { glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, gScratch); }},
      {"ReadPixels packed mismatch", O,
       [] { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, gScratch); }},
      inBeginEnd("ReadPixels",
                 [] { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, gScratch); }),
      // Queries.
      {"GetIntegerv bad", E,
       [] {
         GLint v[16];
         glGetIntegerv(GL_LINE, v);
       }},
      inBeginEnd("GetFloatv",
                 [] {
                   GLfloat v[16];
                   glGetFloatv(GL_LINE_WIDTH, v);
                 }),
      {"IsEnabled bad", E, [] { glIsEnabled(GL_LINE_WIDTH); }},
      inBeginEnd("IsEnabled", [] { glIsEnabled(GL_LIGHTING); }),
      inBeginEnd("GetError", [] { glGetError(); }),
      {"GetString bad", E, [] { glGetString(GL_LINE_WIDTH); }},
      {"GetLightfv bad pname", E,
       [] {
         GLfloat v[4];
         glGetLightfv(GL_LIGHT0, GL_SHININESS, v);
       }},
      {"GetMaterialfv front and back", E,
       [] {
         GLfloat v[4];
         glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, v);
       }},
      {"GetClipPlane bad", E,
       [] {
         GLdouble v[4];
         glGetClipPlane(GL_LIGHT0, v);
       }},
      inBeginEnd("GetPolygonStipple", [] { glGetPolygonStipple(gScratch); }),
  };
}

TEST(StateErrors, EveryRowSetsItsErrorAndKeepsState) {
  for (const ErrorRow& row : rows()) {
    SCOPED_TRACE(row.name);
    TestContext t(4, 4);
    row.setup();
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    const std::vector<double> before = snapshot();
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    if (row.betweenBeginEnd) glBegin(GL_POINTS);
    row.call();
    if (row.betweenBeginEnd) glEnd();
    EXPECT_EQ(glGetError(), row.expected);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));  // one error, cleared once read
    EXPECT_EQ(snapshot(), before);
  }
}

TEST(StateErrors, SnapshotSeesStateChanges) {
  TestContext t;
  const std::vector<double> before = snapshot();
  glLightf(GL_LIGHT5, GL_SPOT_EXPONENT, 3);
  EXPECT_NE(snapshot(), before);
}

TEST(StateErrors, FirstErrorIsKeptUntilRead) {
  TestContext t;
  glEnable(GL_LINE_WIDTH);
  glPointSize(-1);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace softgl::state
