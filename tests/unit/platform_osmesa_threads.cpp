// Each thread has its own current context: two contexts current at the same
// time on two threads draw into their own buffers.
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <barrier>
#include <cstdint>
#include <thread>
#include <vector>

namespace {

struct ThreadResult {
  bool boundOk = false;
  bool sawOwnContext = false;
  GLenum error = GL_INVALID_VALUE;
};

void drawOn(OSMesaContext c, std::vector<uint32_t>& buf, float red, std::barrier<>& sync,
            ThreadResult& out) {
  out.boundOk = OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 16, 16) == GL_TRUE;
  sync.arrive_and_wait();  // both contexts are current now
  for (int i = 0; i < 50; ++i) {
    glClearColor(red, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glFinish();
  out.sawOwnContext = OSMesaGetCurrentContext() == c;
  out.error = glGetError();
  sync.arrive_and_wait();
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

TEST(PlatformOSMesaThreads, TwoThreadsTwoContextsTwoImages) {
  OSMesaContext a = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  OSMesaContext b = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(a && b);
  std::vector<uint32_t> bufA(16 * 16), bufB(16 * 16);
  std::barrier<> sync(2);
  ThreadResult ra, rb;
  std::thread ta(drawOn, a, std::ref(bufA), 1.0f, std::ref(sync), std::ref(ra));
  std::thread tb(drawOn, b, std::ref(bufB), 0.2f, std::ref(sync), std::ref(rb));
  ta.join();
  tb.join();
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);  // this thread never made one current
  for (const ThreadResult* r : {&ra, &rb}) {
    EXPECT_TRUE(r->boundOk);
    EXPECT_TRUE(r->sawOwnContext);
    EXPECT_EQ(r->error, static_cast<GLenum>(GL_NO_ERROR));
  }
  // Little-endian RGBA8: A B G R from the high byte down.
  for (uint32_t p : bufA) ASSERT_EQ(p, 0xFF0000FFu);
  for (uint32_t p : bufB) ASSERT_EQ(p, 0xFF000033u);
  OSMesaDestroyContext(a);
  OSMesaDestroyContext(b);
}

}  // namespace
