// Texture storage: internal formats, what each keeps (quantization to its
// bits, expansion by base format), glGetTexImage's inverse, completeness.
#include <gtest/gtest.h>

#include <GL/glext.h>

#include "state/texture/commands.hpp"
#include "state/texture/internal_formats.hpp"

namespace softgl::state {
namespace {

std::array<uint8_t, 4> store(GLenum internalFormat, std::array<float, 4> rgba) {
  const auto f = internalFormatOf(internalFormat);
  EXPECT_TRUE(f.has_value());
  std::array<uint8_t, 4> out{};
  storeTexels(*f, rgba.data(), 1, out.data());
  return out;
}

TEST(TextureStorage, BaseFormatsExpandAsTheSamplerReads) {
  const std::array<float, 4> c{0.2f, 0.4f, 0.6f, 0.8f};
  EXPECT_EQ(store(GL_ALPHA, c), (std::array<uint8_t, 4>{0, 0, 0, 204}));
  EXPECT_EQ(store(GL_LUMINANCE, c), (std::array<uint8_t, 4>{51, 51, 51, 255}));
  EXPECT_EQ(store(GL_LUMINANCE_ALPHA, c), (std::array<uint8_t, 4>{51, 51, 51, 204}));
  EXPECT_EQ(store(GL_INTENSITY, c), (std::array<uint8_t, 4>{51, 51, 51, 51}));
  EXPECT_EQ(store(GL_RGB, c), (std::array<uint8_t, 4>{51, 102, 153, 255}));
  EXPECT_EQ(store(4, c), (std::array<uint8_t, 4>{51, 102, 153, 204}));
}

TEST(TextureStorage, QuantizesToTheNearestLevel) {
  // float(5/6) = 0.83333331 is 212.49999 levels: 212, although its float
  // product with 255 rounds onto 212.5.
  const float c = 5.0f / 6.0f;
  EXPECT_EQ(store(GL_RGBA8, {c, c, c, c})[0], 212);
  // Just above a half level rounds up (184.50001 -> 185).
  EXPECT_EQ(store(GL_RGBA8, {184.50001f / 255.0f, 0, 0, 0})[0], 185);
}

TEST(TextureStorage, SizedFormatsKeepTheirBits) {
  // RGBA4: 0.5 -> round(7.5) = 8 of 15 -> 8 * 17 = 136.
  EXPECT_EQ(store(GL_RGBA4, {0.5f, 0.5f, 0.5f, 0.5f})[0], 136);
  // RGB5_A1: alpha 0.4 -> 0, 0.6 -> 1.
  EXPECT_EQ(store(GL_RGB5_A1, {0, 0, 0, 0.4f})[3], 0);
  EXPECT_EQ(store(GL_RGB5_A1, {0, 0, 0, 0.6f})[3], 255);
  // R3_G3_B2: blue keeps 2 bits: 0.5 -> round(1.5) = 2 of 3 -> 170.
  EXPECT_EQ(store(GL_R3_G3_B2, {0, 0, 0.5f, 0})[2], 170);
  // 12- and 16-bit formats are held in 8 bits.
  EXPECT_EQ(internalFormatOf(GL_RGBA16)->red, 8);
  EXPECT_EQ(internalFormatOf(GL_RGBA2)->red, 4);
  EXPECT_EQ(store(GL_RGBA16, {1.0f / 255, 0, 0, 1})[0], 1);
}

TEST(TextureStorage, ValuesAreClampedAndNaNIsZero) {
  const auto s = store(GL_RGBA8, {-1.0f, 2.0f, std::numeric_limits<float>::quiet_NaN(), 0.5f});
  EXPECT_EQ(s, (std::array<uint8_t, 4>{0, 255, 0, 128}));
}

TEST(TextureStorage, UnknownInternalFormats) {
  EXPECT_FALSE(internalFormatOf(0).has_value());
  EXPECT_FALSE(internalFormatOf(5).has_value());
  EXPECT_FALSE(internalFormatOf(GL_RGBA32F_ARB).has_value());
  EXPECT_EQ(internalFormatOf(GL_DEPTH_COMPONENT16)->base, raster::TexBaseFormat::Depth);
}

TEST(TextureStorage, GetTexImageConvention) {
  const auto f = internalFormatOf(GL_LUMINANCE_ALPHA);
  const uint8_t t[4] = {51, 51, 51, 204};
  double rgba[4];
  loadTexels(*f, t, 1, rgba);
  EXPECT_EQ(rgba[0], 51 / 255.0);  // exactly the stored byte's value
  EXPECT_EQ(rgba[1], 0.0);
  EXPECT_EQ(rgba[2], 0.0);
  EXPECT_EQ(rgba[3], 204 / 255.0);
}

TextureObject objectWith(int target, std::initializer_list<std::array<int, 3>> sizes) {
  TextureObject obj;
  obj.target = target;
  int level = 0;
  for (const auto& s : sizes) {
    TexImage& im = obj.images[0][static_cast<size_t>(level++)];
    im.width = s[0];
    im.height = s[1];
    im.depth = s[2];
    im.internalFormat = GL_RGBA;
  }
  return obj;
}

TEST(TextureStorage, MipmapCompleteness) {
  TextureObject obj = objectWith(kTex2D, {{4, 2, 1}, {2, 1, 1}, {1, 1, 1}});
  EXPECT_TRUE(textureComplete(obj));  // NEAREST_MIPMAP_LINEAR, levels 0..2
  EXPECT_EQ(lastMipLevel(obj), 2);
  obj.images[0][2].width = 2;
  EXPECT_FALSE(textureComplete(obj));
  obj.params.minFilter = GL_LINEAR;  // no mipmap needed
  EXPECT_TRUE(textureComplete(obj));
  obj.params.minFilter = GL_NEAREST_MIPMAP_NEAREST;
  obj.params.maxLevel = 1;  // level 2 no longer matters
  EXPECT_TRUE(textureComplete(obj));
  obj.params.baseLevel = 1;
  obj.params.maxLevel = 0;  // max < base
  EXPECT_FALSE(textureComplete(obj));
  TextureObject none;
  none.target = kTex2D;
  EXPECT_FALSE(textureComplete(none));
}

TEST(TextureStorage, CubeCompletenessNeedsSixEqualFaces) {
  TextureObject obj;
  obj.target = kTexCube;
  obj.params.minFilter = GL_LINEAR;
  for (int f = 0; f < 6; ++f) {
    TexImage& im = obj.images[static_cast<size_t>(f)][0];
    im.width = im.height = 4;
    im.depth = 1;
    im.internalFormat = GL_RGB;
  }
  EXPECT_TRUE(textureComplete(obj));
  obj.images[3][0].internalFormat = GL_RGBA;
  EXPECT_FALSE(textureComplete(obj));
}

}  // namespace
}  // namespace softgl::state
