// OSMesa context creation, attribute lists, MakeCurrent argument checks,
// share lists and destruction of the current context.
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "platform/osmesa_context.hpp"

namespace {

struct Released {  // every test leaves the thread without a current context
  ~Released() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
};

TEST(PlatformOSMesaContext, CreateContextGivesDepth24Stencil8NoAccum) {
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->gl.config.depthBits, 24);
  EXPECT_EQ(c->gl.config.stencilBits, 8);
  EXPECT_EQ(c->gl.config.accumBits, 0);
  EXPECT_EQ(c->framebuffer.depth.bits, 24);
  EXPECT_EQ(c->framebuffer.stencil.bits, 8);
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaContext, ExtRoundsBitsUpToStoredSizes) {
  struct Case {
    int depth, stencil, accum;
    int wantDepth, wantStencil, wantAccum;
  };
  for (const Case& k :
       {Case{0, 0, 0, 0, 0, 0}, Case{1, 1, 1, 16, 8, 16}, Case{16, 8, 16, 16, 8, 16},
        Case{17, 4, 8, 24, 8, 16}, Case{24, 8, 32, 24, 8, 16}, Case{25, 16, 64, 32, 8, 16},
        Case{32, 8, 0, 32, 8, 0}}) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_BGRA, k.depth, k.stencil, k.accum, nullptr);
    ASSERT_NE(c, nullptr) << k.depth;
    EXPECT_EQ(c->gl.config.depthBits, k.wantDepth) << k.depth;
    EXPECT_EQ(c->gl.config.stencilBits, k.wantStencil) << k.stencil;
    EXPECT_EQ(c->gl.config.accumBits, k.wantAccum) << k.accum;
    EXPECT_EQ(c->framebuffer.accum.bits, k.wantAccum);
    OSMesaDestroyContext(c);
  }
}

TEST(PlatformOSMesaContext, UnsupportedFormatsAndNegativeSizesGiveNull) {
  EXPECT_EQ(OSMesaCreateContext(OSMESA_COLOR_INDEX, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContext(0x1234, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, 0, -1, 0, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, -1, nullptr), nullptr);
}

TEST(PlatformOSMesaContext, AttribsDefaultsAndValues) {
  const int none[] = {0};
  OSMesaContext c = OSMesaCreateContextAttribs(none, nullptr);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->format, static_cast<GLenum>(OSMESA_RGBA));
  EXPECT_EQ(c->gl.config.depthBits, 0);  // as Mesa: the attribute list starts from nothing
  EXPECT_EQ(c->gl.config.stencilBits, 0);
  OSMesaDestroyContext(c);

  const int all[] = {OSMESA_FORMAT,
                     OSMESA_RGB_565,
                     OSMESA_DEPTH_BITS,
                     16,
                     OSMESA_STENCIL_BITS,
                     8,
                     OSMESA_ACCUM_BITS,
                     16,
                     OSMESA_PROFILE,
                     OSMESA_COMPAT_PROFILE,
                     OSMESA_CONTEXT_MAJOR_VERSION,
                     1,
                     OSMESA_CONTEXT_MINOR_VERSION,
                     1,
                     0};
  c = OSMesaCreateContextAttribs(all, nullptr);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->format, static_cast<GLenum>(OSMESA_RGB_565));
  EXPECT_EQ(c->gl.config.depthBits, 16);
  EXPECT_EQ(c->gl.config.stencilBits, 8);
  EXPECT_EQ(c->gl.config.accumBits, 16);
  OSMesaDestroyContext(c);

  c = OSMesaCreateContextAttribs(nullptr, nullptr);  // Mesa crashes; we read it as empty
  EXPECT_NE(c, nullptr);
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaContext, AttribsRefuseWhatWeCannotProvide) {
  const std::vector<std::vector<int>> refused = {
      {0x99, 1, 0},                                                    // unknown attribute
      {OSMESA_FORMAT, OSMESA_COLOR_INDEX, 0},                          // no colour index
      {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0},                        // no core profile
      {OSMESA_PROFILE, 0x99, 0},                                       // not a profile
      {OSMESA_CONTEXT_MAJOR_VERSION, 2, 0},                            // newer than 1.x
      {OSMESA_CONTEXT_MAJOR_VERSION, 0, 0},                            // no version 0
      {OSMESA_CONTEXT_MINOR_VERSION, -1, 0},                           // negative minor
      {OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION,  // newer minor
       softgl::platform::kContextMinorVersion + 1, 0},
      {OSMESA_DEPTH_BITS, -8, 0}};
  for (const auto& a : refused)
    EXPECT_EQ(OSMesaCreateContextAttribs(a.data(), nullptr), nullptr) << a[0];
}

TEST(PlatformOSMesaContext, ShareListSharesListsTexturesAndBuffers) {
  OSMesaContext a = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  OSMesaContext b = OSMesaCreateContext(OSMESA_RGBA, a);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->gl.lists.table, b->gl.lists.table);
  EXPECT_NE(a->gl.lists.table, c->gl.lists.table);
  EXPECT_EQ(a->gl.texture.objects.names, b->gl.texture.objects.names);
  EXPECT_NE(a->gl.texture.objects.names, c->gl.texture.objects.names);
  EXPECT_EQ(a->gl.buffers.names, b->gl.buffers.names);
  // The default textures (name 0) stay per context.
  EXPECT_NE(a->gl.texture.objects.defaults[0], b->gl.texture.objects.defaults[0]);
  EXPECT_TRUE(a->gl.texture.objects.shared());
  EXPECT_FALSE(c->gl.texture.objects.shared());
  OSMesaDestroyContext(a);  // b keeps the table alive
  EXPECT_EQ(b->gl.lists.table.use_count(), 1);
  OSMesaDestroyContext(b);
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaContext, MakeCurrentRejectsBadArgumentsAndKeepsTheOldBinding) {
  Released released;
  std::vector<uint32_t> buf(64 * 64);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  OSMesaContext c565 = OSMesaCreateContext(OSMESA_RGB_565, nullptr);
  OSMesaContext cRgb = OSMesaCreateContext(OSMESA_RGB, nullptr);
  ASSERT_TRUE(c && c565 && cRgb);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 8, 8));

  EXPECT_FALSE(OSMesaMakeCurrent(c, nullptr, GL_UNSIGNED_BYTE, 8, 8));
  EXPECT_FALSE(OSMesaMakeCurrent(nullptr, buf.data(), GL_UNSIGNED_BYTE, 8, 8));
  EXPECT_FALSE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 0, 8));
  EXPECT_FALSE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 8, -1));
  EXPECT_FALSE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE,
                                 softgl::platform::kMaxDrawableSize + 1, 1));
  EXPECT_FALSE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 1, 100000));
  EXPECT_FALSE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_SHORT_5_6_5, 8, 8));
  EXPECT_FALSE(OSMesaMakeCurrent(c, buf.data(), GL_INT, 8, 8));
  EXPECT_FALSE(OSMesaMakeCurrent(c565, buf.data(), GL_UNSIGNED_BYTE, 8, 8));
  EXPECT_FALSE(OSMesaMakeCurrent(cRgb, buf.data(), GL_FLOAT, 8, 8));        // no 3-channel float
  EXPECT_FALSE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_SHORT, 8, 8));  // no 16-bit channels

  EXPECT_EQ(OSMesaGetCurrentContext(), c);
  EXPECT_EQ(c->width, 8);
  EXPECT_EQ(c->framebuffer.color.base, buf.data());
  EXPECT_EQ(c->gl.framebuffer, &c->framebuffer);

  OSMesaDestroyContext(c);
  OSMesaDestroyContext(c565);
  OSMesaDestroyContext(cRgb);
}

TEST(PlatformOSMesaContext, MakeCurrentBindsTheFramebufferAndSetsTheViewportOnce) {
  Released released;
  std::vector<uint32_t> buf(32 * 32);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 16, 8));
  EXPECT_EQ(softgl::state::currentContext(), &c->gl);
  EXPECT_EQ(c->gl.viewport.width, 16);
  EXPECT_EQ(c->gl.viewport.height, 8);
  EXPECT_EQ(c->framebuffer.depth.values.size(), 16u * 8u);
  EXPECT_EQ(c->framebuffer.stencil.values.size(), 16u * 8u);
  // A new size resizes the ancillary buffers but, as in Mesa, keeps the viewport.
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 32, 4));
  EXPECT_EQ(c->framebuffer.depth.values.size(), 32u * 4u);
  EXPECT_EQ(c->gl.viewport.width, 16);
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaContext, NullNullReleasesAndDestroyingTheCurrentContextUnbinds) {
  std::vector<uint32_t> buf(8 * 8);
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 8, 8));
  EXPECT_TRUE(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0));
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  EXPECT_EQ(softgl::state::currentContext(), nullptr);

  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 8, 8));
  OSMesaDestroyContext(c);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  EXPECT_EQ(softgl::state::currentContext(), nullptr);
  OSMesaDestroyContext(nullptr);  // harmless
}

TEST(PlatformOSMesaContext, DestroyingAnotherContextKeepsTheCurrentOne) {
  Released released;
  std::vector<uint32_t> buf(8 * 8);
  OSMesaContext a = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  OSMesaContext b = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(a, buf.data(), GL_UNSIGNED_BYTE, 8, 8));
  OSMesaDestroyContext(b);
  EXPECT_EQ(OSMesaGetCurrentContext(), a);
  OSMesaDestroyContext(a);
}

TEST(PlatformOSMesaContext, GetProcAddressFindsOnlyOurExports) {
  EXPECT_EQ(OSMesaGetProcAddress("OSMesaMakeCurrent"),
            reinterpret_cast<OSMESAproc>(&OSMesaMakeCurrent));
  EXPECT_EQ(OSMesaGetProcAddress("glClear"), reinterpret_cast<OSMESAproc>(&glClear));
  EXPECT_EQ(OSMesaGetProcAddress("glob"), nullptr);  // libc's, not ours
  EXPECT_EQ(OSMesaGetProcAddress("glNoSuchFunction"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress("malloc"), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress(""), nullptr);
  EXPECT_EQ(OSMesaGetProcAddress(nullptr), nullptr);
}

TEST(PlatformOSMesaContext, GLReportsTheBitsOfTheBoundBuffers) {
  Released released;
  std::vector<uint16_t> buf(4 * 4);
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGB_565, 12, 3, 9, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_SHORT_5_6_5, 4, 4));
  const std::pair<GLenum, GLint> want[] = {{GL_RED_BITS, 5},        {GL_GREEN_BITS, 6},
                                           {GL_BLUE_BITS, 5},       {GL_ALPHA_BITS, 0},
                                           {GL_DEPTH_BITS, 16},     {GL_STENCIL_BITS, 8},
                                           {GL_ACCUM_RED_BITS, 16}, {GL_ACCUM_ALPHA_BITS, 16}};
  for (const auto& [pname, bits] : want) {
    GLint v = -1;
    glGetIntegerv(pname, &v);
    EXPECT_EQ(v, bits) << std::hex << pname;
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  OSMesaDestroyContext(c);
}

TEST(PlatformOSMesaContext, TheHighestVersionAttribsAcceptIsGLVersion) {
  Released released;
  const int attribs[] = {OSMESA_CONTEXT_MAJOR_VERSION, softgl::platform::kContextMajorVersion,
                         OSMESA_CONTEXT_MINOR_VERSION, softgl::platform::kContextMinorVersion, 0};
  OSMesaContext c = OSMesaCreateContextAttribs(attribs, nullptr);
  ASSERT_NE(c, nullptr);
  std::vector<uint32_t> buf(4);
  ASSERT_TRUE(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 2, 2));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  ASSERT_NE(version, nullptr);
  int major = 0, minor = 0;
  ASSERT_EQ(std::sscanf(version, "%d.%d", &major, &minor), 2) << version;
  EXPECT_EQ(major, softgl::platform::kContextMajorVersion) << version;
  EXPECT_EQ(minor, softgl::platform::kContextMinorVersion) << version;
  OSMesaDestroyContext(c);
}

}  // namespace
