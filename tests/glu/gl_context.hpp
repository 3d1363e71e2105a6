#pragma once
// A fixture with a current OSMesa RGBA context on a small user buffer, so the
// public GLU entry points can be run through GL and read back.
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <vector>

namespace softgl::glu::test {

class GluWithContext : public ::testing::Test {
 protected:
  static constexpr int kSize = 32;

  void SetUp() override {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    ASSERT_NE(context_, nullptr);
    pixels_.assign(kSize * kSize * 4, 0);
    ASSERT_TRUE(OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  }
  void TearDown() override {
    if (context_) OSMesaDestroyContext(context_);
  }

  // Reads matrix `which` (GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX) as column-major doubles.
  static std::vector<double> matrix(GLenum which) {
    std::vector<double> m(16, -99.0);
    glGetDoublev(which, m.data());
    return m;
  }

  // Pixels of the colour buffer whose red channel is set.
  int litPixels() {
    glFinish();
    int n = 0;
    for (std::size_t i = 0; i < pixels_.size(); i += 4) n += pixels_[i] > 127;
    return n;
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> pixels_;
};

}  // namespace softgl::glu::test
