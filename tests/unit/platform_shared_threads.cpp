// Two contexts sharing lists, textures and buffers, current in two threads at
// once: creating, binding, using and deleting objects concurrently must keep
// the shared name tables whole. Each thread works on its own objects and
// checks what it made; both then see the same tables.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <thread>
#include <vector>

#include "platform/osmesa_context.hpp"

namespace {

constexpr int kRounds = 4000;

// One thread's work; returns the number of rounds whose checks held.
int churn(OSMesaContext ctx, int seed) {
  std::vector<GLubyte> color(16 * 16 * 4);
  if (!OSMesaMakeCurrent(ctx, color.data(), GL_UNSIGNED_BYTE, 16, 16)) return -1;
  int good = 0;
  std::array<GLubyte, 4 * 4 * 4> texels{};
  for (int round = 0; round < kRounds; ++round) {
    const auto value = GLubyte(seed * 64 + round % 64);
    texels.fill(value);
    GLuint tex[3];
    glGenTextures(3, tex);
    for (GLuint t : tex) {
      glBindTexture(GL_TEXTURE_2D, t);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    }
    std::array<GLubyte, 4 * 4 * 4> back{};
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());

    const GLuint list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    glClearColor(float(value) / 255.0f, 0, 0, 1);
    glEndList();
    glNewList(list + 1, GL_COMPILE);
    glCallList(list);
    glEndList();
    glCallList(list + 1);
    GLfloat clear[4] = {};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);

    GLuint buf[2];
    glGenBuffers(2, buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    glBufferData(GL_ARRAY_BUFFER, 64, texels.data(), GL_STATIC_DRAW);
    GLubyte firstByte = 0;
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 1, &firstByte);

    const bool ok = back[0] == value && back.back() == value &&
                    int(clear[0] * 255.0f + 0.5f) == value && firstByte == value &&
                    glIsList(list) && glIsTexture(tex[2]) && glIsBuffer(buf[0]) &&
                    glGetError() == GL_NO_ERROR;
    glDeleteBuffers(2, buf);
    glDeleteLists(list, 2);
    glDeleteTextures(3, tex);
    // (Whether the names are gone is checked at the end: the other thread
    // may take a freed name at once.)
    good += ok;
  }
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  return good;
}

TEST(PlatformSharedThreads, ConcurrentObjectsInSharedContexts) {
  OSMesaContext a = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  OSMesaContext b = OSMesaCreateContext(OSMESA_RGBA, a);
  ASSERT_TRUE(a && b);
  int goodA = 0, goodB = 0;
  std::thread ta([&] { goodA = churn(a, 1); });
  std::thread tb([&] { goodB = churn(b, 2); });
  ta.join();
  tb.join();
  EXPECT_EQ(goodA, kRounds);
  EXPECT_EQ(goodB, kRounds);
  // Everything made was deleted: the shared tables are empty again.
  EXPECT_TRUE(a->gl.lists.table->lists.empty());
  EXPECT_TRUE(a->gl.texture.objects.names->named.empty());
  EXPECT_TRUE(a->gl.buffers.names->objects.empty());
  OSMesaDestroyContext(b);
  OSMesaDestroyContext(a);
}

}  // namespace
