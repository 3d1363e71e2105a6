// Our libGLU.so.1 against the system's (Mesa's libGLU) on the same recording
// GL: gluBuild1D/2D/3DMipmaps(Levels) must make the same glTexImage calls
// with the same bytes and leave the same pixel-store state, for every type
// and a spread of sizes and unpack settings. Excluded: the shapes and
// settings where libGLU reads or writes outside its buffers (its results
// there depend on whatever memory lies beyond), listed at each sweep.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <GL/glu.h>

#include <cstring>
#include <vector>

#include "fake_gl.hpp"

namespace softgl::glu_match {
namespace {

using Build1D = GLint (*)(GLenum, GLint, GLsizei, GLenum, GLenum, const void*);
using Build2D = GLint (*)(GLenum, GLint, GLsizei, GLsizei, GLenum, GLenum, const void*);
using Build3D = GLint (*)(GLenum, GLint, GLsizei, GLsizei, GLsizei, GLenum, GLenum, const void*);
using Scale = GLint (*)(GLenum, GLsizei, GLsizei, GLenum, const void*, GLsizei, GLsizei, GLenum,
                        void*);
using Build3DLevels = GLint (*)(GLenum, GLint, GLsizei, GLsizei, GLsizei, GLenum, GLenum, GLint,
                                GLint, GLint, const void*);

struct Glu {
  void* handle = nullptr;
  Build1D build1D = nullptr;
  Build2D build2D = nullptr;
  Build3D build3D = nullptr;
  Build3DLevels build3DLevels = nullptr;
  Scale scale = nullptr;
  explicit Glu(const char* path) {
    handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!handle) return;
    build1D = reinterpret_cast<Build1D>(dlsym(handle, "gluBuild1DMipmaps"));
    build2D = reinterpret_cast<Build2D>(dlsym(handle, "gluBuild2DMipmaps"));
    build3D = reinterpret_cast<Build3D>(dlsym(handle, "gluBuild3DMipmaps"));
    build3DLevels = reinterpret_cast<Build3DLevels>(dlsym(handle, "gluBuild3DMipmapLevels"));
    scale = reinterpret_cast<Scale>(dlsym(handle, "gluScaleImage"));
  }
  bool ok() const { return build1D && build2D && build3D && build3DLevels && scale; }
};

Glu& ours() {
  static Glu g(SOFTGL_OUR_GLU);
  return g;
}
Glu& theirs() {
  static Glu g(SOFTGL_SYSTEM_GLU);
  return g;
}

struct TypeCase {
  const char* name;
  GLenum format, type;
  int bytes;  // per pixel
};

const TypeCase kTypes[] = {
    {"UNSIGNED_BYTE RGBA", GL_RGBA, GL_UNSIGNED_BYTE, 4},
    {"UNSIGNED_BYTE RGB", GL_RGB, GL_UNSIGNED_BYTE, 3},
    {"UNSIGNED_BYTE LUMINANCE", GL_LUMINANCE, GL_UNSIGNED_BYTE, 1},
    {"BYTE RGBA", GL_RGBA, GL_BYTE, 4},
    {"UNSIGNED_SHORT RGB", GL_RGB, GL_UNSIGNED_SHORT, 6},
    {"SHORT LUMINANCE_ALPHA", GL_LUMINANCE_ALPHA, GL_SHORT, 4},
    {"UNSIGNED_INT RGBA", GL_RGBA, GL_UNSIGNED_INT, 16},
    {"INT RGB", GL_RGB, GL_INT, 12},
    {"FLOAT RGBA", GL_RGBA, GL_FLOAT, 16},
    {"3_3_2", GL_RGB, GL_UNSIGNED_BYTE_3_3_2, 1},
    {"2_3_3_REV", GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV, 1},
    {"5_6_5", GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2},
    {"5_6_5_REV", GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, 2},
    {"4_4_4_4", GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, 2},
    {"4_4_4_4_REV", GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, 2},
    {"5_5_5_1", GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, 2},
    {"1_5_5_5_REV", GL_RGBA, GL_UNSIGNED_SHORT_1_5_5_5_REV, 2},
    {"8_8_8_8", GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, 4},
    {"8_8_8_8_REV", GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, 4},
    {"10_10_10_2", GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, 4},
    {"2_10_10_10_REV", GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV, 4},
};

bool packed(GLenum type) {
  return type != GL_UNSIGNED_BYTE && type != GL_BYTE && type != GL_UNSIGNED_SHORT &&
         type != GL_SHORT && type != GL_UNSIGNED_INT && type != GL_INT && type != GL_FLOAT;
}

// A fixed pseudo-random image of n bytes; floats in [0, 1].
std::vector<uint8_t> pattern(std::size_t n, GLenum type, unsigned seed) {
  std::vector<uint8_t> out(n + 64);
  for (auto& b : out) {
    seed = seed * 1103515245u + 12345u;
    b = uint8_t(seed >> 16);
  }
  if (type == GL_FLOAT)
    for (std::size_t i = 0; i + 4 <= out.size(); i += 4) {
      const float f = float(out[i]) / 255.0f;
      std::memcpy(&out[i], &f, 4);
    }
  return out;
}

struct Store {
  GLint alignment = 1, rowLength = 0, skipRows = 0, skipPixels = 0, imageHeight = 0, skipImages = 0,
        swap = 0;
};

void apply(const Store& s) {
  FakeGl& gl = fakeGl();
  gl.reset();
  gl.store[GL_UNPACK_ALIGNMENT] = s.alignment;
  gl.store[GL_UNPACK_ROW_LENGTH] = s.rowLength;
  gl.store[GL_UNPACK_SKIP_ROWS] = s.skipRows;
  gl.store[GL_UNPACK_SKIP_PIXELS] = s.skipPixels;
  gl.store[GL_UNPACK_IMAGE_HEIGHT] = s.imageHeight;
  gl.store[GL_UNPACK_SKIP_IMAGES] = s.skipImages;
  gl.store[GL_UNPACK_SWAP_BYTES] = s.swap;
  gl.store[GL_PACK_ALIGNMENT] = 1;
}

struct Outcome {
  GLint rc = 0;
  std::vector<TexImageCall> calls;
  std::map<GLenum, GLint> store;
};

template <typename Call>
Outcome run(const Store& s, Call call) {
  apply(s);
  Outcome o;
  o.rc = call();
  o.calls = fakeGl().calls;
  o.store = fakeGl().store;
  return o;
}

// Compares one build; returns whether it matched.
bool same(const Outcome& a, const Outcome& b, const std::string& what) {
  bool ok = a.rc == b.rc && a.store == b.store && a.calls.size() == b.calls.size();
  EXPECT_EQ(a.rc, b.rc) << what;
  EXPECT_EQ(a.store, b.store) << what << ": pixel-store state after the build";
  EXPECT_EQ(a.calls.size(), b.calls.size()) << what << ": glTexImage calls";
  for (std::size_t i = 0; i < std::min(a.calls.size(), b.calls.size()); ++i) {
    if (a.calls[i] == b.calls[i]) continue;
    ok = false;
    std::size_t at = 0;
    while (at < std::min(a.calls[i].bytes.size(), b.calls[i].bytes.size()) &&
           a.calls[i].bytes[at] == b.calls[i].bytes[at])
      ++at;
    ADD_FAILURE() << what << ": call " << i << "\n  ours   " << a.calls[i].describe()
                  << "\n  libGLU " << b.calls[i].describe() << "\n  first differing byte " << at;
  }
  return ok;
}

class LibGluMatch : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!theirs().ok()) GTEST_SKIP() << "no system libGLU at " << SOFTGL_SYSTEM_GLU;
    ASSERT_TRUE(ours().ok()) << dlerror();
  }
};

struct Size3 {
  GLsizei w, h, d;
};

// 3D: every type on cubes (power of two and rescaled); unpacked types also on
// boxes and slices, with padded and skipped unpack layouts. Left out, where
// libGLU strays outside its buffers: packed types on shapes whose levels pass
// through a one-row or one-column slice (its packed slice walk advances two
// images per pixel), unpack layouts with padded rows on images of depth > 1
// (its image walk adds the pad per image), unpadded uploads whose rows the
// alignment would pad (group sizes not a multiple of 4 use alignment 1), and
// shapes whose height reaches 1 while width and depth are still above 1 (such
// as 4x1x8: its image size then stops following the width, and the next
// halving reads the buffer's never-written tail).
TEST_F(LibGluMatch, Build3DMipmaps) {
  const Size3 cubes[] = {{4, 4, 4}, {8, 8, 8}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}, {3, 3, 3}};
  const Size3 boxes[] = {{8, 4, 2}, {2, 8, 4},  {1, 4, 8}, {1, 1, 8}, {8, 2, 1},
                         {8, 8, 1}, {16, 2, 4}, {6, 3, 5}, {7, 2, 9}, {1, 1, 3}};
  int compared = 0, matched = 0;
  unsigned seed = 1;
  for (const TypeCase& t : kTypes) {
    std::vector<Size3> sizes(std::begin(cubes), std::end(cubes));
    if (!packed(t.type)) sizes.insert(sizes.end(), std::begin(boxes), std::end(boxes));
    for (const Size3 s : sizes) {
      std::vector<Store> stores = {Store{}};
      if (t.bytes % 4 == 0) stores.push_back(Store{4, 0, 0, 0, 0, 0, 0});
      stores.push_back(Store{1, 0, 1, 2, 0, 1, 0});                      // skips
      stores.push_back(Store{1, 0, 0, 0, s.h + 2, 0, 0});                // image height
      if (s.d == 1) stores.push_back(Store{1, s.w + 3, 0, 0, 0, 0, 0});  // row length
      stores.push_back(Store{1, 0, 0, 0, 0, 0, 1});                      // swap bytes
      for (const Store& st : stores) {
        const std::size_t n = std::size_t(t.bytes) * std::size_t(std::max(st.rowLength, s.w)) *
                              std::size_t(s.h + st.skipRows + 2) *
                              std::size_t(s.d + st.skipImages + 1) * 2;
        const std::vector<uint8_t> data = pattern(n, t.type, seed++);
        const auto call = [&](Glu& g) {
          return [&] {
            return g.build3D(GL_TEXTURE_3D, GL_RGBA, s.w, s.h, s.d, t.format, t.type, data.data());
          };
        };
        const std::string what =
            std::string(t.name) + " " + std::to_string(s.w) + "x" + std::to_string(s.h) + "x" +
            std::to_string(s.d) + " align " + std::to_string(st.alignment) + " rowlen " +
            std::to_string(st.rowLength) + " skips " + std::to_string(st.skipRows) + "/" +
            std::to_string(st.skipPixels) + "/" + std::to_string(st.skipImages) + " imgh " +
            std::to_string(st.imageHeight) + " swap " + std::to_string(st.swap);
        ++compared;
        matched += same(run(st, call(ours())), run(st, call(theirs())), what);
      }
    }
  }
  std::printf("gluBuild3DMipmaps: %d of %d builds identical to libGLU\n", matched, compared);
}

// The Levels form: level ranges, a user level above 0, and the proxy-free
// path with non-power-of-two sizes.
TEST_F(LibGluMatch, Build3DMipmapLevels) {
  struct L {
    Size3 s;
    GLint user, base, max;
  } const cases[] = {{{8, 8, 8}, 0, 1, 2}, {{8, 4, 2}, 2, 2, 5}, {{4, 4, 4}, 1, 1, 3},
                     {{8, 8, 8}, 0, 0, 3}, {{4, 4, 4}, 0, 3, 9}, {{6, 4, 4}, 0, 0, 2}};
  int compared = 0, matched = 0;
  for (const TypeCase& t : {kTypes[0], kTypes[4], kTypes[8], kTypes[13]})
    for (const L& c : cases) {
      const std::vector<uint8_t> data =
          pattern(std::size_t(t.bytes * c.s.w * c.s.h * c.s.d), t.type, 7);
      const auto call = [&](Glu& g) {
        return [&] {
          return g.build3DLevels(GL_TEXTURE_3D, GL_RGBA8, c.s.w, c.s.h, c.s.d, t.format, t.type,
                                 c.user, c.base, c.max, data.data());
        };
      };
      ++compared;
      matched += same(run(Store{}, call(ours())), run(Store{}, call(theirs())),
                      std::string(t.name) + " levels " + std::to_string(c.user) + "/" +
                          std::to_string(c.base) + "/" + std::to_string(c.max));
    }
  std::printf("gluBuild3DMipmapLevels: %d of %d builds identical to libGLU\n", matched, compared);
}

// Errors, in libGLU's order, and the proxy fallback when nothing fits.
TEST_F(LibGluMatch, Build3DErrorsAndFit) {
  const uint8_t data[64] = {};
  struct E {
    GLsizei w, h, d;
    GLenum format, type;
  } const cases[] = {{4, 4, 4, GL_RGBA, GL_BITMAP},
                     {0, 4, 4, GL_RGBA, GL_BITMAP},
                     {4, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE},
                     {4, 4, 4, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4},
                     {4, 4, 4, 0x1234, GL_UNSIGNED_BYTE},
                     {4, -1, 4, GL_RGBA, GL_UNSIGNED_BYTE},
                     {2, 2, 2, GL_LUMINANCE, GL_UNSIGNED_BYTE}};
  for (const E& e : cases) {
    const auto call = [&](Glu& g) {
      return
          [&] { return g.build3D(GL_TEXTURE_3D, GL_RGBA, e.w, e.h, e.d, e.format, e.type, data); };
    };
    same(run(Store{}, call(ours())), run(Store{}, call(theirs())), "error case");
  }
  fakeGl().maxSize = 2;  // forces closestFit3D down
  const std::vector<uint8_t> big = pattern(16 * 16 * 8 * 4, GL_UNSIGNED_BYTE, 3);
  const auto call = [&](Glu& g) {
    return [&] {
      return g.build3D(GL_TEXTURE_3D, GL_RGBA, 16, 16, 8, GL_RGBA, GL_UNSIGNED_BYTE, big.data());
    };
  };
  const Outcome a = run(Store{}, call(ours())), b = run(Store{}, call(theirs()));
  same(a, b, "proxy fit");
  EXPECT_FALSE(a.calls.empty());
  fakeGl().maxSize = 64;
}

// 1D and 2D through the same harness: every type, power-of-two and rescaled.
// 1D leaves out the packed types: libGLU filters their 16-bit form as one
// component a pixel, so it computes only the first third or quarter of each
// level and uploads the rest of its buffer uninitialised; ours filters every
// component.
TEST_F(LibGluMatch, Build1DAnd2DMipmaps) {
  int compared = 0, matched = 0;
  unsigned seed = 100;
  for (const TypeCase& t : kTypes) {
    const Size3 sizes[] = {{8, 8, 1}, {5, 3, 1}, {8, 1, 1}, {1, 4, 1}, {16, 4, 1}};
    for (const Size3 s : sizes) {
      const std::vector<uint8_t> data = pattern(std::size_t(t.bytes * s.w * s.h), t.type, seed++);
      const auto call2 = [&](Glu& g) {
        return [&] {
          return g.build2D(GL_TEXTURE_2D, GL_RGBA, s.w, s.h, t.format, t.type, data.data());
        };
      };
      ++compared;
      matched +=
          same(run(Store{}, call2(ours())), run(Store{}, call2(theirs())),
               std::string(t.name) + " 2D " + std::to_string(s.w) + "x" + std::to_string(s.h));
      if (packed(t.type)) continue;
      const auto call1 = [&](Glu& g) {
        return
            [&] { return g.build1D(GL_TEXTURE_1D, GL_RGBA, s.w, t.format, t.type, data.data()); };
      };
      ++compared;
      matched += same(run(Store{}, call1(ours())), run(Store{}, call1(theirs())),
                      std::string(t.name) + " 1D " + std::to_string(s.w));
    }
  }
  std::printf("gluBuild1D/2DMipmaps: %d of %d builds identical to libGLU\n", matched, compared);
}

// gluScaleImage: every type, shrinking, enlarging and mixed, with swapped
// input and output.
TEST_F(LibGluMatch, ScaleImage) {
  const Size3 sizes[][2] = {{{8, 8, 1}, {3, 5, 1}},
                            {{5, 3, 1}, {8, 8, 1}},
                            {{7, 2, 1}, {2, 7, 1}},
                            {{4, 4, 1}, {2, 2, 1}}};
  int compared = 0, matched = 0;
  unsigned seed = 500;
  for (const TypeCase& t : kTypes)
    for (const auto& io : sizes)
      for (const GLint swap : {0, 1}) {
        const std::vector<uint8_t> in =
            pattern(std::size_t(t.bytes * io[0].w * io[0].h), t.type, seed++);
        const auto call = [&](Glu& g, std::vector<uint8_t>& out) {
          apply(Store{1, 0, 0, 0, 0, 0, swap});
          fakeGl().store[GL_PACK_SWAP_BYTES] = swap;
          out.assign(std::size_t(t.bytes * io[1].w * io[1].h) + 16, 0xA5);
          return g.scale(t.format, io[0].w, io[0].h, t.type, in.data(), io[1].w, io[1].h, t.type,
                         out.data());
        };
        std::vector<uint8_t> a, b;
        const GLint ra = call(ours(), a), rb = call(theirs(), b);
        ++compared;
        const bool ok = ra == rb && a == b;
        matched += ok;
        EXPECT_TRUE(ok) << t.name << " " << io[0].w << "x" << io[0].h << " -> " << io[1].w << "x"
                        << io[1].h << " swap " << swap;
      }
  std::printf("gluScaleImage: %d of %d scales identical to libGLU\n", matched, compared);
}

}  // namespace
}  // namespace softgl::glu_match
