// Buffer objects through the entry points (GL 1.5 §2.9): names, stores,
// mapping, errors, array and index sourcing, and the bounds of a draw.
#define GL_GLEXT_PROTOTYPES 1
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "state/vertex/buffer_objects.hpp"
#include "state_queries_support.hpp"

namespace softgl::state {
namespace {

using apitest::error;
using apitest::getInt;
using apitest::ndc;
using apitest::TestContext;

const void* offset(size_t bytes) {
  return reinterpret_cast<const void*>(bytes);
}

GLint param(GLenum target, GLenum pname) {
  GLint v = -1;
  glGetBufferParameteriv(target, pname, &v);
  return v;
}

TEST(StateBufferObjects, NamesAreLowestUnusedAndBecomeObjectsWhenBound) {
  TestContext t;
  GLuint b[3] = {};
  glGenBuffers(3, b);
  EXPECT_EQ(b[0], 1u);
  EXPECT_EQ(b[2], 3u);
  EXPECT_EQ(glIsBuffer(b[0]), GL_FALSE);
  glBindBuffer(GL_ARRAY_BUFFER, b[1]);
  EXPECT_EQ(glIsBuffer(b[1]), GL_TRUE);
  EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 0);
  EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), GL_STATIC_DRAW);
  EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), GL_READ_WRITE);
  glDeleteBuffers(1, &b[0]);
  GLuint again = 0;
  glGenBuffers(1, &again);
  EXPECT_EQ(again, 1u);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateBufferObjects, DataSubDataAndReadBack) {
  TestContext t;
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, 8, nullptr, GL_DYNAMIC_READ);
  std::array<uint8_t, 8> out{};
  out.fill(9);
  glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, 8, out.data());
  EXPECT_EQ(out, (std::array<uint8_t, 8>{}));  // a new store reads back as zeros
  const uint8_t patch[3] = {1, 2, 3};
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 5, 3, patch);
  glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, 8, out.data());
  EXPECT_EQ(out, (std::array<uint8_t, 8>{0, 0, 0, 0, 0, 1, 2, 3}));
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 6, 3, patch);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, INT64_MAX, 2, patch);  // offset + size wraps
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  EXPECT_EQ(param(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_USAGE), GL_DYNAMIC_READ);
}

TEST(StateBufferObjects, ErrorsInSpecOrder) {
  TestContext t;
  const uint8_t d[4] = {};
  glBufferData(GL_ARRAY_BUFFER, 4, d, GL_STATIC_DRAW);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));  // nothing bound
  glBindBuffer(GL_ARRAY_BUFFER, 5);
  glBufferData(GL_TEXTURE_2D, -1, d, 0);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glBufferData(GL_ARRAY_BUFFER, -1, d, 0);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glBufferData(GL_ARRAY_BUFFER, 4, d, 0);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glBufferData(GL_ARRAY_BUFFER, kMaxBufferBytes + 1, nullptr, GL_STATIC_DRAW);
  EXPECT_EQ(error(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 0);
  glGenBuffers(-1, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glBegin(GL_POINTS);
  glGenBuffers(1, nullptr);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
}

TEST(StateBufferObjects, HugeGenCountIsOutOfMemory) {
  TestContext t;
  GLuint one = 0;
  glGenBuffers(0x7FFFFFFF, &one);  // would need 8 GiB of names: refused before writing
  EXPECT_EQ(error(), GLenum(GL_OUT_OF_MEMORY));
  EXPECT_EQ(one, 0u);
  glGenQueries(0x7FFFFFFF, &one);
  EXPECT_EQ(error(), GLenum(GL_OUT_OF_MEMORY));
}

TEST(StateBufferObjects, MappingRules) {
  TestContext t;
  glBindBuffer(GL_ARRAY_BUFFER, 1);
  glBufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_STREAM_DRAW);
  EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_STATIC_DRAW), nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  auto* p = static_cast<uint8_t*>(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY));
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), GL_TRUE);
  EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), GL_WRITE_ONLY);
  void* q = nullptr;
  glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q);
  EXPECT_EQ(q, p);
  EXPECT_EQ(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  p[15] = 42;
  uint8_t b = 0;
  glGetBufferSubData(GL_ARRAY_BUFFER, 15, 1, &b);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_TRUE);
  glGetBufferSubData(GL_ARRAY_BUFFER, 15, 1, &b);
  EXPECT_EQ(b, 42);
  EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_FALSE);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &q);
  EXPECT_EQ(q, nullptr);
  // glBufferData ends a mapping.
  glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
  glBufferData(GL_ARRAY_BUFFER, 4, nullptr, GL_STATIC_DRAW);
  EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), GL_FALSE);
  EXPECT_EQ(param(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), GL_READ_WRITE);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateBufferObjects, DeleteResetsEveryBindingAndTheArrayPointer) {
  TestContext t;
  glBindBuffer(GL_ARRAY_BUFFER, 3);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 3);
  glVertexPointer(2, GL_FLOAT, 0, offset(8));
  glClientActiveTexture(GL_TEXTURE1);
  glTexCoordPointer(2, GL_FLOAT, 0, offset(4));
  glClientActiveTexture(GL_TEXTURE0);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_BUFFER_BINDING), 3);
  const GLuint name = 3;
  glDeleteBuffers(1, &name);
  EXPECT_EQ(getInt(GL_ARRAY_BUFFER_BINDING), 0);
  EXPECT_EQ(getInt(GL_ELEMENT_ARRAY_BUFFER_BINDING), 0);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_BUFFER_BINDING), 0);
  glClientActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(getInt(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING), 0);
  // The offset is not left behind as a client address: the array reads nothing.
  void* p = &p;
  glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
  EXPECT_EQ(p, nullptr);
  glEnableClientState(GL_VERTEX_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateBufferObjects, SecondaryColorAndFogCoordArraysRecordAndDropTheirBuffer) {
  TestContext t;
  glBindBuffer(GL_ARRAY_BUFFER, 4);
  glSecondaryColorPointer(3, GL_FLOAT, 0, offset(12));
  glFogCoordPointer(GL_FLOAT, 0, offset(4));
  EXPECT_EQ(getInt(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING), 4);
  EXPECT_EQ(getInt(GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING), 4);
  const GLuint name = 4;
  glDeleteBuffers(1, &name);
  EXPECT_EQ(getInt(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING), 0);
  EXPECT_EQ(getInt(GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING), 0);
  void* p = &p;
  glGetPointerv(GL_FOG_COORDINATE_ARRAY_POINTER, &p);
  EXPECT_EQ(p, nullptr);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

// GL_CLIENT_VERTEX_ARRAY_BIT holds ARRAY_BUFFER_BINDING and
// ELEMENT_ARRAY_BUFFER_BINDING (tables 6.7-6.8) beside the arrays.
TEST(StateBufferObjects, ClientAttribStackSavesTheBufferBindings) {
  TestContext t;
  glBindBuffer(GL_ARRAY_BUFFER, 1);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 2);
  glVertexPointer(2, GL_FLOAT, 0, offset(0));
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glBindBuffer(GL_ARRAY_BUFFER, 5);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glVertexPointer(2, GL_FLOAT, 0, offset(0));
  glPopClientAttrib();
  EXPECT_EQ(getInt(GL_ARRAY_BUFFER_BINDING), 1);
  EXPECT_EQ(getInt(GL_ELEMENT_ARRAY_BUFFER_BINDING), 2);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_BUFFER_BINDING), 1);
  // A buffer deleted while its binding sat on the stack comes back unbound.
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  const GLuint one = 1;
  glDeleteBuffers(1, &one);
  glPopClientAttrib();
  EXPECT_EQ(getInt(GL_ARRAY_BUFFER_BINDING), 0);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_BUFFER_BINDING), 0);
  EXPECT_EQ(getInt(GL_ELEMENT_ARRAY_BUFFER_BINDING), 2);
  // GL_CLIENT_PIXEL_STORE_BIT alone leaves the bindings alone.
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glPopClientAttrib();
  EXPECT_EQ(getInt(GL_ELEMENT_ARRAY_BUFFER_BINDING), 0);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

// A red triangle over the whole 8x8 buffer, its vertices in a buffer.
struct BufferedTriangle {
  TestContext t;
  GLuint vbo = 1, ibo = 2;
  BufferedTriangle() {
    const float v[6] = {-1, -1, 3, -1, -1, 3};
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    const GLushort idx[3] = {0, 1, 2};
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
    glColor3f(1, 0, 0);
  }
  bool drawn() const { return t.at(4, 4)[0] == 255; }
};

TEST(StateBufferObjects, DrawsFromBuffers) {
  BufferedTriangle s;
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(s.drawn());
}

TEST(StateBufferObjects, ReadsPastTheStoreAreErrorsAndDrawNothing) {
  BufferedTriangle s;
  glDrawArrays(GL_TRIANGLES, 1, 3);  // element 3 is past the 3-element store
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, offset(2));  // indices past the store
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  const GLuint far[3] = {0, 1, 0xFFFFFFFFu};  // an index far past the vertices
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, far);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glBegin(GL_POINTS);
  glArrayElement(7);
  glEnd();
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  // A stride that puts the last element's end one byte past the store.
  glBindBuffer(GL_ARRAY_BUFFER, s.vbo);
  glVertexPointer(2, GL_FLOAT, 9, nullptr);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  glVertexPointer(2, GL_FLOAT, 0, offset(1u << 31));  // an offset past the store
  glDrawArrays(GL_POINTS, 0, 1);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  EXPECT_FALSE(s.drawn());
}

TEST(StateBufferObjects, MappedSourcesAreErrorsAlsoInLists) {
  BufferedTriangle s;
  glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, nullptr);
  glEndList();
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));  // raised when the list runs
  glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER);
  glCallList(list);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  EXPECT_FALSE(s.drawn());
  glDrawArrays(GL_TRIANGLES, 0, 0);  // nothing read, nothing to check
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
}

TEST(StateBufferObjects, ListsReadBuffersAtCompileTime) {
  BufferedTriangle s;
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEndList();
  const float off[6] = {5, 5, 6, 5, 5, 6};  // moves the triangle off screen
  glBindBuffer(GL_ARRAY_BUFFER, s.vbo);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof off, off);
  glCallList(list);
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  EXPECT_TRUE(s.drawn());
}

TEST(StateBufferObjects, SharedNamespaceSeesOneStore) {
  TestContext t;
  glBindBuffer(GL_ARRAY_BUFFER, 4);
  Context other(ContextConfig{});
  other.buffers.names = t.ctx.buffers.names;
  EXPECT_NE(findBuffer(other, 4), nullptr);
  EXPECT_EQ(other.buffers.arrayBuffer, 0u);  // bindings stay per context
}

TEST(StateBufferObjects, BindingQueriesAndMultisampleAndCompressedLimits) {
  TestContext t;
  EXPECT_EQ(getInt(GL_SAMPLE_BUFFERS), 0);
  EXPECT_EQ(getInt(GL_SAMPLES), 0);
  EXPECT_EQ(getInt(GL_NUM_COMPRESSED_TEXTURE_FORMATS), 0);
  GLint formats[4] = {-1, -1, -1, -1};
  glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, formats);
  EXPECT_EQ(formats[0], -1);  // an empty list writes nothing
  EXPECT_EQ(error(), GLenum(GL_NO_ERROR));
  glSampleCoverage(std::numeric_limits<float>::quiet_NaN(), GL_TRUE);
  EXPECT_EQ(apitest::getFloat(GL_SAMPLE_COVERAGE_VALUE), 0.0f);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 4, 4, 0, 16, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
  glGetCompressedTexImage(GL_TEXTURE_2D, 0, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_OPERATION));
  // Levels past the largest possible one are GL_INVALID_VALUE (§6.1.4).
  glGetCompressedTexImage(GL_TEXTURE_2D, 1000, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_VALUE));
  glGetCompressedTexImage(GL_PROXY_TEXTURE_2D, 0, nullptr);
  EXPECT_EQ(error(), GLenum(GL_INVALID_ENUM));
}

}  // namespace
}  // namespace softgl::state
