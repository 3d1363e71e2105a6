// Occlusion queries through the entry points (GL 1.5 §4.1.6): counts of the
// fragments that pass, object life and errors.
#define GL_GLEXT_PROTOTYPES 1
#include "state_queries_support.hpp"

namespace softgl::state {
namespace {

using apitest::error;
using apitest::TestContext;

GLuint samples(GLuint q) {
  GLuint n = 0xDEAD;
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
  return n;
}

void quad(float z) {
  glBegin(GL_QUADS);
  glVertex3f(-1, -1, z);
  glVertex3f(1, -1, z);
  glVertex3f(1, 1, z);
  glVertex3f(-1, 1, z);
  glEnd();
}

TEST(StateOcclusionQueries, CountsFragmentsThatPassEveryTest) {
  TestContext t(8, 8);
  glEnable(GL_DEPTH_TEST);
  glClear(GL_DEPTH_BUFFER_BIT);
  glBeginQuery(GL_SAMPLES_PASSED, 1);
  quad(0);
  glEndQuery(GL_SAMPLES_PASSED);
  EXPECT_EQ(samples(1), 64u);
  glBeginQuery(GL_SAMPLES_PASSED, 2);
  quad(0.5f);  // behind: fails GL_LESS everywhere
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  quad(-0.5f);  // in front, nothing written but all counted
  glEndQuery(GL_SAMPLES_PASSED);
  EXPECT_EQ(samples(2), 64u);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 3, 2);
  glDisable(GL_DEPTH_TEST);
  glBeginQuery(GL_SAMPLES_PASSED, 1);
  quad(0);
  quad(0);
  glEndQuery(GL_SAMPLES_PASSED);
  EXPECT_EQ(samples(1), 12u);
  EXPECT_EQ(samples(2), 64u);  // each object keeps its own result
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateOcclusionQueries, ObjectLifeAndErrors) {
  TestContext t;
  GLuint q[2] = {};
  glGenQueries(2, q);
  EXPECT_EQ(glIsQuery(q[0]), GL_FALSE);
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glBeginQuery(GL_SAMPLES_PASSED, 0);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glBeginQuery(GL_TEXTURE_2D, q[0]);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  EXPECT_EQ(glIsQuery(q[0]), GL_TRUE);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  GLint cur = 0;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  EXPECT_EQ(cur, static_cast<GLint>(q[0]));
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT_AVAILABLE, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glDeleteQueries(1, &q[0]);  // ends the active query
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  EXPECT_EQ(cur, 0);
  glEndQuery(GL_SAMPLES_PASSED);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  GLint bits = 0;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
  EXPECT_EQ(bits, 64);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &bits);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

TEST(StateOcclusionQueries, ResultsSaturateInSignedQueries) {
  TestContext t;
  glBeginQuery(GL_SAMPLES_PASSED, 3);
  glEndQuery(GL_SAMPLES_PASSED);
  t.ctx.buffers.queries[3].samples = uint64_t{1} << 40;
  GLint i = 0;
  GLuint u = 0;
  glGetQueryObjectiv(3, GL_QUERY_RESULT, &i);
  glGetQueryObjectuiv(3, GL_QUERY_RESULT, &u);
  EXPECT_EQ(i, 0x7FFFFFFF);
  EXPECT_EQ(u, 0xFFFFFFFFu);
}

}  // namespace
}  // namespace softgl::state
