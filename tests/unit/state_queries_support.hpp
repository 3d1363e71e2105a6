#pragma once
// A current context over a small RGBA8 framebuffer, for tests that call the
// real entry points.
#include <cstdint>
#include <vector>

#include <GL/gl.h>
#include <gtest/gtest.h>

#include "state/core/context.hpp"

namespace softgl::state::apitest {

struct TestContext {
  std::vector<uint8_t> pixels;
  raster::Framebuffer fb;
  Context ctx;
  TestContext(int w = 8, int h = 8, int depthBits = 24, int stencilBits = 8)
      : pixels(static_cast<size_t>(w * h * 4), 0),
        ctx(ContextConfig{depthBits, stencilBits, 0, false}) {
    fb.color = {pixels.data(), w, h, w * 4, true, raster::ColorFormat::RGBA8, true};
    fb.depth.bits = depthBits;
    fb.stencil.bits = stencilBits;
    fb.resizeAncillary();
    bindFramebuffer(ctx, &fb);
    setCurrentContext(&ctx);
  }
  ~TestContext() { setCurrentContext(nullptr); }
  TestContext(const TestContext&) = delete;
  TestContext& operator=(const TestContext&) = delete;
  const uint8_t* at(int x, int y) const {
    return &pixels[static_cast<size_t>((y * fb.width() + x) * 4)];
  }
};

inline GLenum error() {
  return glGetError();
}

inline GLint getInt(GLenum pname) {
  GLint v[16] = {};
  glGetIntegerv(pname, v);
  return v[0];
}
inline GLfloat getFloat(GLenum pname) {
  GLfloat v[16] = {};
  glGetFloatv(pname, v);
  return v[0];
}

// Window pixel centre (x, y) of a w x h viewport in normalized device
// coordinates, with identity matrices.
inline float ndc(int p, int size) {
  return (static_cast<float>(p) + 0.5f) / static_cast<float>(size) * 2.0f - 1.0f;
}

}  // namespace softgl::state::apitest
