// Display lists through the entry points (GL 1.5 §5.4): compile modes,
// nesting, glCallLists' types and base, naming, and the commands that are
// executed instead of compiled.
#include <array>
#include <cstring>
#include <vector>

#include "state/lists/display_lists.hpp"
#include "state_queries_support.hpp"

namespace softgl::state {
namespace {

using apitest::error;
using apitest::getInt;
using apitest::TestContext;

// Installs `dl` as list `name`, as glEndList does.
void defineList(Context& ctx, GLuint name, DisplayList dl) {
  ctx.lists.table->lists[name] = std::make_shared<const DisplayList>(std::move(dl));
}

// Defines list `name` as one command that logs the name; a test reads the
// log to see which lists ran, in which order.
void defineLoggingList(Context& ctx, GLuint name, std::vector<GLuint>& log) {
  DisplayList dl;
  dl.commands.emplace_back([name, &log](Context&) { log.push_back(name); });
  defineList(ctx, name, std::move(dl));
}

std::array<float, 4> currentColor() {
  std::array<float, 4> c{};
  glGetFloatv(GL_CURRENT_COLOR, c.data());
  return c;
}

TEST(StateLists, CompileRecordsWithoutExecuting) {
  TestContext t;
  glNewList(1, GL_COMPILE);
  glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
  glEndList();
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(currentColor()[0], 1.0f);  // not executed while compiling
  glCallList(1);
  EXPECT_EQ(currentColor()[1], 0.5f);
}

TEST(StateLists, CompileAndExecuteDoesBoth) {
  TestContext t;
  glNewList(1, GL_COMPILE_AND_EXECUTE);
  glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
  glEndList();
  EXPECT_EQ(currentColor()[0], 0.25f);
  glColor4f(1, 1, 1, 1);
  glCallList(1);
  EXPECT_EQ(currentColor()[0], 0.25f);
}

TEST(StateLists, ListStateQueries) {
  TestContext t;
  EXPECT_EQ(getInt(GL_LIST_INDEX), 0);
  EXPECT_EQ(getInt(GL_LIST_MODE), 0);
  glNewList(7, GL_COMPILE_AND_EXECUTE);
  EXPECT_EQ(getInt(GL_LIST_INDEX), 7);
  EXPECT_EQ(getInt(GL_LIST_MODE), GL_COMPILE_AND_EXECUTE);
  EXPECT_EQ(glIsList(7), GL_FALSE);  // does not exist before glEndList
  glEndList();
  EXPECT_EQ(glIsList(7), GL_TRUE);
  EXPECT_EQ(getInt(GL_MAX_LIST_NESTING), 64);
  glListBase(12);
  EXPECT_EQ(getInt(GL_LIST_BASE), 12);
}

TEST(StateLists, NestingStopsAtSixtyFourLevels) {
  TestContext t;
  int runs = 0;
  DisplayList dl;
  dl.commands.emplace_back([&runs](Context&) { ++runs; });
  dl.commands.emplace_back([](Context& c) { callList(c, 1); });  // calls itself
  defineList(t.ctx, 1, std::move(dl));
  glCallList(1);
  EXPECT_EQ(runs, 64);
  EXPECT_EQ(t.ctx.lists.callDepth, 0);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateLists, CallListIsRecordedByName) {
  TestContext t;
  std::vector<GLuint> log;
  defineLoggingList(t.ctx, 1, log);
  glNewList(2, GL_COMPILE);
  glCallList(1);
  glEndList();
  EXPECT_TRUE(log.empty());
  {  // redefined after list 2 was compiled
    DisplayList dl;
    dl.commands.emplace_back([&log](Context&) { log.push_back(1); });
    dl.commands.emplace_back([&log](Context&) { log.push_back(100); });
    defineList(t.ctx, 1, std::move(dl));
  }
  glCallList(2);
  EXPECT_EQ(log, (std::vector<GLuint>{1, 100}));
  glDeleteLists(1, 1);
  log.clear();
  glCallList(2);  // the callee is gone: nothing happens
  EXPECT_TRUE(log.empty());
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateLists, CallListInsideCompileAndExecuteRunsOnce) {
  TestContext t;
  std::vector<GLuint> log;
  defineLoggingList(t.ctx, 1, log);
  glNewList(2, GL_COMPILE_AND_EXECUTE);
  glCallList(1);
  glEndList();
  EXPECT_EQ(log, (std::vector<GLuint>{1}));
  glCallList(2);
  EXPECT_EQ(log, (std::vector<GLuint>{1, 1}));
}

struct CallListsCase {
  GLenum type;
  std::vector<uint8_t> bytes;  // the array as memory
};

template <typename T>
std::vector<uint8_t> asBytes(std::initializer_list<T> values) {
  std::vector<uint8_t> b(values.size() * sizeof(T));
  std::memcpy(b.data(), values.begin(), b.size());
  return b;
}

TEST(StateLists, CallListsDecodesEveryTypeAndAddsTheBase) {
  TestContext t;
  std::vector<GLuint> log;
  for (GLuint n : {11u, 12u, 13u, 10u + 258u, 10u + 65539u}) defineLoggingList(t.ctx, n, log);
  glListBase(10);
  const std::vector<CallListsCase> cases = {
      {GL_BYTE, asBytes<GLbyte>({1, 3, 2})},
      {GL_UNSIGNED_BYTE, asBytes<GLubyte>({1, 3, 2})},
      {GL_SHORT, asBytes<GLshort>({1, 3, 2})},
      {GL_UNSIGNED_SHORT, asBytes<GLushort>({1, 3, 2})},
      {GL_INT, asBytes<GLint>({1, 3, 2})},
      {GL_UNSIGNED_INT, asBytes<GLuint>({1, 3, 2})},
      {GL_FLOAT, asBytes<GLfloat>({1.0f, 3.0f, 2.0f})},
      {GL_2_BYTES, {0, 1, 0, 3, 0, 2}},
      {GL_3_BYTES, {0, 0, 1, 0, 0, 3, 0, 0, 2}},
      {GL_4_BYTES, {0, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0, 2}},
  };
  for (const CallListsCase& c : cases) {
    log.clear();
    glCallLists(3, c.type, c.bytes.data());
    EXPECT_EQ(log, (std::vector<GLuint>{11, 13, 12})) << "type 0x" << std::hex << c.type;
    EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  }
  // Multi-byte groups are big-endian: 0x01 0x02 is 258.
  log.clear();
  const GLubyte two[] = {1, 2};
  glCallLists(1, GL_2_BYTES, two);
  const GLubyte four[] = {0, 1, 0, 3};
  glCallLists(1, GL_4_BYTES, four);
  EXPECT_EQ(log, (std::vector<GLuint>{268, 65549}));
}

TEST(StateLists, CallListsErrors) {
  TestContext t;
  const GLint names[] = {1};
  glCallLists(1, GL_DOUBLE, names);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glCallLists(-1, GL_INT, names);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glCallLists(-1, 0x1234, names);  // as Mesa: the type is checked first
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glCallLists(0, GL_INT, nullptr);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateLists, CompiledCallListsKeepsNamesAndReadsBaseAtExecution) {
  TestContext t;
  std::vector<GLuint> log;
  for (GLuint n : {1u, 2u, 21u, 22u}) defineLoggingList(t.ctx, n, log);
  GLubyte names[] = {1, 2};
  glNewList(50, GL_COMPILE);
  glCallLists(2, GL_UNSIGNED_BYTE, names);
  glCallLists(1, GL_DOUBLE, names);  // its error is raised when the list runs
  glEndList();
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  names[0] = 2;  // the list holds copies
  glListBase(20);
  glCallList(50);
  EXPECT_EQ(log, (std::vector<GLuint>{21, 22}));
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

TEST(StateLists, ListBaseIsCompiled) {
  TestContext t;
  glNewList(1, GL_COMPILE);
  glListBase(5);
  glEndList();
  EXPECT_EQ(getInt(GL_LIST_BASE), 0);
  glCallList(1);
  EXPECT_EQ(getInt(GL_LIST_BASE), 5);
}

TEST(StateLists, NewListAndEndListErrors) {
  TestContext t;
  glNewList(0, GL_COMPILE);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glNewList(1, GL_RENDER);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  EXPECT_EQ(getInt(GL_LIST_INDEX), 0);
  glEndList();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glNewList(1, GL_COMPILE);
  glNewList(2, GL_COMPILE);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(getInt(GL_LIST_INDEX), 1);
  glEndList();
  EXPECT_EQ(glIsList(1), GL_TRUE);
  EXPECT_EQ(glIsList(2), GL_FALSE);
  glBegin(GL_POINTS);
  glNewList(3, GL_COMPILE);
  EXPECT_EQ(t.ctx.lists.compiling, false);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
}

TEST(StateLists, GenListsFindsAFreeContiguousRange) {
  TestContext t;
  EXPECT_EQ(glGenLists(0), 0u);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glGenLists(-1), 0u);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glNewList(2, GL_COMPILE);
  glEndList();
  const GLuint first = glGenLists(3);  // 1 is free but 1..3 is not
  EXPECT_EQ(first, 3u);
  for (GLuint n = 3; n < 6; ++n) EXPECT_EQ(glIsList(n), GL_TRUE);  // empty lists exist
  EXPECT_EQ(glGenLists(1), 1u);
  EXPECT_EQ(glGenLists(2), 6u);
  glCallList(4);  // an empty list runs fine
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateLists, DeleteListsRemovesARange) {
  TestContext t;
  const GLuint first = glGenLists(5);
  glDeleteLists(first + 1, 2);
  EXPECT_EQ(glIsList(first), GL_TRUE);
  EXPECT_EQ(glIsList(first + 1), GL_FALSE);
  EXPECT_EQ(glIsList(first + 2), GL_FALSE);
  EXPECT_EQ(glIsList(first + 3), GL_TRUE);
  glDeleteLists(first, -1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(glIsList(first), GL_TRUE);
  glDeleteLists(0, 0x7FFFFFFF);  // a huge range walks the table
  EXPECT_EQ(glIsList(first + 4), GL_FALSE);
  EXPECT_EQ(glIsList(0), GL_FALSE);
}

TEST(StateLists, DeletingTheListUnderConstructionKeepsTheNewOne) {
  TestContext t;
  glNewList(5, GL_COMPILE);
  glColor4f(0, 0, 0, 0);
  glEndList();
  glNewList(5, GL_COMPILE);
  glDeleteLists(5, 1);  // executes now: removes the old list 5
  EXPECT_EQ(glIsList(5), GL_FALSE);
  glColor4f(0.5f, 0.5f, 0.5f, 0.5f);
  glEndList();
  EXPECT_EQ(glIsList(5), GL_TRUE);
  glColor4f(1, 1, 1, 1);
  glCallList(5);
  EXPECT_EQ(currentColor()[0], 0.5f);
}

TEST(StateLists, NonCompiledCommandsExecuteImmediately) {
  TestContext t;
  glNewList(1, GL_COMPILE);
  glPixelStorei(GL_PACK_ALIGNMENT, 2);
  glEnableClientState(GL_VERTEX_ARRAY);
  const GLuint generated = glGenLists(1);
  GLint align = 0;
  glGetIntegerv(GL_PACK_ALIGNMENT, &align);
  const GLboolean isList = glIsList(generated);
  GLfloat v[2] = {0, 0};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glEndList();
  EXPECT_EQ(align, 2);
  EXPECT_EQ(isList, GL_TRUE);
  EXPECT_NE(generated, 0u);
  EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GL_TRUE);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), 2);
  EXPECT_TRUE(t.ctx.lists.table->lists.at(1)->commands.empty());  // none of them recorded
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glCallList(1);
  EXPECT_EQ(getInt(GL_PACK_ALIGNMENT), 4);
  EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GL_FALSE);
}

TEST(StateLists, ErrorsOfCompiledCommandsAreRaisedAtExecution) {
  TestContext t;
  glNewList(1, GL_COMPILE);
  glShadeModel(GL_RENDER);
  glEndList();
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glCallList(1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

TEST(StateLists, CompiledDrawArraysReadsTheArraysAtCompileTime) {
  TestContext t(4, 4);
  GLfloat verts[] = {apitest::ndc(1, 4), apitest::ndc(2, 4)};
  GLubyte colors[] = {255, 0, 0, 255};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, verts);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  glNewList(1, GL_COMPILE);
  glDrawArrays(GL_POINTS, 0, 1);
  glEndList();
  EXPECT_EQ(t.at(1, 2)[0], 0);  // compiled only
  colors[0] = 0;
  colors[1] = 255;  // later changes do not reach the list
  verts[0] = apitest::ndc(3, 4);
  glDisableClientState(GL_COLOR_ARRAY);
  glCallList(1);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(t.at(1, 2)[0], 255);
  EXPECT_EQ(t.at(1, 2)[1], 0);
  EXPECT_EQ(t.at(3, 2)[0], 0);
}

TEST(StateLists, SharedTableIsSeenByBothContexts) {
  TestContext t;
  Context other{ContextConfig{}};
  other.lists.table = t.ctx.lists.table;  // what a share list does
  glNewList(9, GL_COMPILE);
  glEndList();
  setCurrentContext(&other);
  EXPECT_EQ(glIsList(9), GL_TRUE);
  setCurrentContext(&t.ctx);
}

}  // namespace
}  // namespace softgl::state
