// A steady frame allocates nothing: every benchmark scene (bench/scenes.hpp) is drawn once to
// warm up, then once more while every heap allocation, from any thread, is counted.
//
// The count comes from this executable's own malloc, calloc, realloc and aligned allocation
// functions, which the dynamic linker binds in place of the C library's for every library in
// the process (operator new calls malloc); they forward to glibc's __libc_* entry points.
// Under a sanitizer, which provides its own allocator, nothing is interposed and the test is
// skipped.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "../../bench/scenes.hpp"
#include "state/core/context.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SOFTGL_ALLOC_COUNTING 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SOFTGL_ALLOC_COUNTING 0
#endif
#endif
#ifndef SOFTGL_ALLOC_COUNTING
#define SOFTGL_ALLOC_COUNTING 1
#endif

namespace {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void noteAllocation() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

#if SOFTGL_ALLOC_COUNTING
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) noexcept {
  noteAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  noteAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  noteAllocation();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  noteAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  noteAllocation();
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif

namespace softgl::alloctest {
namespace {

// A current context over a small RGBA8 framebuffer with a depth buffer.
struct SceneContext {
  std::vector<uint8_t> pixels;
  raster::Framebuffer fb;
  state::Context ctx;
  SceneContext(int w, int h) : pixels(static_cast<size_t>(w * h * 4), 0), ctx(state::ContextConfig{24, 0, 0, false}) {
    fb.color = {pixels.data(), w, h, w * 4, true, raster::ColorFormat::RGBA8, true};
    fb.depth.bits = 24;
    fb.resizeAncillary();
    state::bindFramebuffer(ctx, &fb);
    state::setCurrentContext(&ctx);
    glViewport(0, 0, w, h);
  }
  ~SceneContext() { state::setCurrentContext(nullptr); }
  SceneContext(const SceneContext&) = delete;
  SceneContext& operator=(const SceneContext&) = delete;
};

// Allocations during the second frame of `name` (fewer triangles and layers than the
// benchmark: what is steady does not depend on how many).
long steadyFrameAllocations(const char* name) {
  SceneContext t(96, 64);
  bench::SceneOptions options;
  options.width = 96;
  options.height = 64;
  const std::string scene = name;
  options.count = scene == "tris100k" || scene == "tris1m" ? 6000 : scene == "fill100" ? 4 : 0;
  std::unique_ptr<bench::Scene> s = bench::makeScene(name);
  s->setup(options);
  s->frame();
  glFinish();
  allocations = 0;
  counting = true;
  s->frame();
  glFinish();
  counting = false;
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  s->teardown();
  return allocations.load();
}

TEST(SteadyFrames, CountingSeesAnAllocation) {
  if (!SOFTGL_ALLOC_COUNTING) GTEST_SKIP() << "a sanitizer owns the allocator";
  allocations = 0;
  counting = true;
  auto* v = new std::vector<int>(100);
  counting = false;
  delete v;
  EXPECT_GE(allocations.load(), 2);  // the vector and its elements
}

TEST(SteadyFrames, CountingSeesTheLibrarysAllocations) {
  if (!SOFTGL_ALLOC_COUNTING) GTEST_SKIP() << "a sanitizer owns the allocator";
  SceneContext t(8, 8);
  allocations = 0;
  counting = true;
  glNewList(1, GL_COMPILE);  // a new list is allocated at glEndList
  glEndList();
  counting = false;
  EXPECT_GE(allocations.load(), 1);
}

class SteadyFrame : public testing::TestWithParam<const char*> {};

TEST_P(SteadyFrame, AllocatesNothing) {
  if (!SOFTGL_ALLOC_COUNTING) GTEST_SKIP() << "a sanitizer owns the allocator";
  EXPECT_EQ(steadyFrameAllocations(GetParam()), 0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, SteadyFrame,
                         testing::ValuesIn(bench::sceneNames().begin(), bench::sceneNames().end()),
                         [](const testing::TestParamInfo<const char*>& param) {
                           return std::string(param.param);
                         });

}  // namespace
}  // namespace softgl::alloctest
