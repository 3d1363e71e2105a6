// glMultiDraw* (GL 1.4), multisample state (GL 1.3) and the transpose
// matrices' null argument, through the entry points.
#define GL_GLEXT_PROTOTYPES 1
#include "state_queries_support.hpp"

namespace softgl::state {
namespace {

using apitest::error;
using apitest::getFloat;
using apitest::TestContext;

TEST(StateMultiDraw, DrawsEachEntryAfterCheckingAllCounts) {
  TestContext t(4, 1);
  const float v[8] = {-0.75f, 0, -0.25f, 0, 0.25f, 0, 0.75f, 0};  // pixel centres
  glVertexPointer(2, GL_FLOAT, 0, v);
  glEnableClientState(GL_VERTEX_ARRAY);
  glColor3f(1, 1, 1);
  const GLint first[2] = {0, 2};
  GLsizei count[2] = {1, -1};
  glMultiDrawArrays(GL_POINTS, first, count, 2);  // one bad count: nothing drawn
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(t.at(0, 0)[0], 0);
  glMultiDrawArrays(GL_POINTS, first, count, -1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  count[1] = 2;
  glMultiDrawArrays(0x0B71, first, count, 2);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glMultiDrawArrays(GL_POINTS, first, count, 2);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.at(0, 0)[0], 255);
  EXPECT_EQ(t.at(1, 0)[0], 0);
  EXPECT_EQ(t.at(3, 0)[0], 255);
  const GLubyte idx[1] = {1};
  const void* lists[1] = {idx};
  const GLsizei one[1] = {1};
  glMultiDrawElements(GL_POINTS, one, GL_UNSIGNED_BYTE, lists, 1);
  EXPECT_EQ(t.at(1, 0)[0], 255);
  glMultiDrawElements(GL_POINTS, nullptr, GL_UNSIGNED_BYTE, nullptr, 3);  // no arrays: nothing
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateMultisample, StateIsKeptPushedAndPopped) {
  TestContext t;
  EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_COVERAGE), GL_FALSE);
  glSampleCoverage(1.5f, GL_TRUE);
  EXPECT_EQ(getFloat(GL_SAMPLE_COVERAGE_VALUE), 1.0f);
  glPushAttrib(GL_MULTISAMPLE_BIT);
  glSampleCoverage(0.25f, GL_FALSE);
  glDisable(GL_MULTISAMPLE);
  glEnable(GL_SAMPLE_ALPHA_TO_ONE);
  EXPECT_EQ(getFloat(GL_SAMPLE_COVERAGE_VALUE), 0.25f);
  glPopAttrib();
  EXPECT_EQ(getFloat(GL_SAMPLE_COVERAGE_VALUE), 1.0f);
  GLboolean inv = GL_FALSE;
  glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &inv);
  EXPECT_EQ(inv, GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_MULTISAMPLE), GL_TRUE);
  EXPECT_EQ(glIsEnabled(GL_SAMPLE_ALPHA_TO_ONE), GL_FALSE);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateTransposeMatrices, NullIsIgnoredAndValuesAreTransposed) {
  TestContext t;
  glLoadTransposeMatrixf(nullptr);
  glMultTransposeMatrixd(nullptr);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  const GLfloat m[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  glLoadTransposeMatrixf(m);
  GLfloat out[16] = {};
  glGetFloatv(GL_MODELVIEW_MATRIX, out);
  EXPECT_EQ(out[1], 5.0f);  // column 0, row 1 is row 1's first element
  EXPECT_EQ(out[4], 2.0f);
  glGetFloatv(GL_TRANSPOSE_MODELVIEW_MATRIX, out);
  EXPECT_EQ(out[1], 2.0f);
}

TEST(StateMatrices, NullLoadAndMultMatrixAreIgnored) {
  TestContext t;
  glLoadMatrixf(nullptr);
  glLoadMatrixd(nullptr);
  glMultMatrixf(nullptr);
  glMultMatrixd(nullptr);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  GLfloat out[16] = {};
  glGetFloatv(GL_MODELVIEW_MATRIX, out);
  EXPECT_EQ(out[0], 1.0f);  // still the identity
  EXPECT_EQ(out[1], 0.0f);
}

}  // namespace
}  // namespace softgl::state
