// GL_GENERATE_MIPMAP of bordered textures (GL 1.5 §3.8.8): every derived level
// keeps the border, each border texel the mean of the finer level's border
// texels along the edge (2x2 on a 3D face), corners from corners. Expected
// texels are computed by hand from linear ramps, whose box means are exact.
#include <gtest/gtest.h>

#include <vector>

#include <GL/glext.h>

#include "state/texture/commands.hpp"

namespace softgl::state {
namespace {

// Red = 10 x + 20 y + 4 z of store position (x, y, z) (border included); green
// 200 on corners, 100 on the rest of the border, 0 inside; blue 0, alpha 255.
std::vector<uint8_t> ramp(int w, int h, int d, bool yBorder, bool zBorder) {
  std::vector<uint8_t> img;
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int edges = (x == 0 || x == w - 1) + (yBorder && (y == 0 || y == h - 1)) +
                          (zBorder && (z == 0 || z == d - 1));
        const int corner = 1 + (yBorder ? 1 : 0) + (zBorder ? 1 : 0);
        img.push_back(static_cast<uint8_t>(10 * x + 20 * y + 4 * z));
        img.push_back(static_cast<uint8_t>(edges == corner ? 200 : edges > 0 ? 100 : 0));
        img.push_back(0);
        img.push_back(255);
      }
  return img;
}

const TexImage& level(Context& ctx, GLenum target, int l) {
  return boundTexture(ctx, targetIndexOf(target)).images[0][static_cast<size_t>(l)];
}

uint8_t texel(const TexImage& im, int x, int y, int z, int c) {
  const auto at = (static_cast<std::size_t>(z) * static_cast<std::size_t>(im.height) +
                   static_cast<std::size_t>(y)) *
                      static_cast<std::size_t>(im.width) +
                  static_cast<std::size_t>(x);
  return im.texels.rgba[4 * at + static_cast<std::size_t>(c)];
}

// The mean store coordinate (x 2, to stay integral) that derived position p
// of a level of `size` texels covers, for the 6 -> 4 -> 3 chain with border 1.
int meanTwice(int l, int p) {
  static const int k1[4] = {0, 3, 7, 10};  // 0, (1+2)/2, (3+4)/2, 5
  static const int k2[3] = {0, 5, 10};     // 0, (1.5+3.5)/2, 5
  return l == 1 ? k1[p] : k2[p];
}

// Uploads the ramp as level 0 (border 1, 4 interior texels a dimension) of
// `target` with GL_GENERATE_MIPMAP on.
void uploadRamp(Context& ctx, int dims, GLenum target) {
  texParameteri(ctx, target, GL_GENERATE_MIPMAP, GL_TRUE);
  const int h = dims >= 2 ? 6 : 1, d = dims >= 3 ? 6 : 1;
  const std::vector<uint8_t> img = ramp(6, h, d, dims >= 2, dims >= 3);
  texImage(ctx, dims, target, 0, GL_RGBA, 6, h, d, 1, GL_RGBA, GL_UNSIGNED_BYTE,
           texSource(ctx, 6, h, d, GL_RGBA, GL_UNSIGNED_BYTE, img.data()));
}

TEST(TextureMipmapBorder, Generated2DLevelsFilterTheBorder) {
  Context ctx({});
  uploadRamp(ctx, 2, GL_TEXTURE_2D);
  ASSERT_EQ(ctx.error, GL_NO_ERROR);
  for (int l = 1; l <= 2; ++l) {
    const TexImage& im = level(ctx, GL_TEXTURE_2D, l);
    ASSERT_EQ(im.border, 1);
    ASSERT_EQ(im.width, l == 1 ? 4 : 3);
    ASSERT_EQ(im.height, im.width);
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        const int red = (10 * meanTwice(l, x) + 20 * meanTwice(l, y)) / 2;
        const int edges = (x == 0 || x == im.width - 1) + (y == 0 || y == im.height - 1);
        EXPECT_EQ(texel(im, x, y, 0, 0), red) << "level " << l << " at " << x << "," << y;
        EXPECT_EQ(texel(im, x, y, 0, 1), edges == 2   ? 200
                                         : edges == 1 ? 100
                                                      : 0)
            << "level " << l << " at " << x << "," << y;
        EXPECT_EQ(texel(im, x, y, 0, 3), 255);
      }
  }
  // The 1x1 level: its interior texel is the mean of the finer 2x2 interior.
  EXPECT_EQ(texel(level(ctx, GL_TEXTURE_2D, 2), 1, 1, 0, 0), 75);
}

TEST(TextureMipmapBorder, Generated1DLevelsKeepTheEndTexels) {
  Context ctx({});
  uploadRamp(ctx, 1, GL_TEXTURE_1D);
  ASSERT_EQ(ctx.error, GL_NO_ERROR);
  const std::vector<std::vector<int>> red = {{0, 15, 35, 50}, {0, 25, 50}};
  for (int l = 1; l <= 2; ++l) {
    const TexImage& im = level(ctx, GL_TEXTURE_1D, l);
    ASSERT_EQ(im.width, static_cast<int>(red[static_cast<size_t>(l - 1)].size()));
    ASSERT_EQ(im.height, 1);
    for (int x = 0; x < im.width; ++x) {
      EXPECT_EQ(texel(im, x, 0, 0, 0), red[static_cast<size_t>(l - 1)][static_cast<size_t>(x)]);
      EXPECT_EQ(texel(im, x, 0, 0, 1), x == 0 || x == im.width - 1 ? 200 : 0);
    }
  }
}

TEST(TextureMipmapBorder, Generated3DLevelsFilterFacesEdgesAndCorners) {
  Context ctx({});
  uploadRamp(ctx, 3, GL_TEXTURE_3D);
  ASSERT_EQ(ctx.error, GL_NO_ERROR);
  for (int l = 1; l <= 2; ++l) {
    const TexImage& im = level(ctx, GL_TEXTURE_3D, l);
    ASSERT_EQ(im.depth, l == 1 ? 4 : 3);
    for (int z = 0; z < im.depth; ++z)
      for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
          const int red = (10 * meanTwice(l, x) + 20 * meanTwice(l, y) + 4 * meanTwice(l, z)) / 2;
          const int n = im.width - 1;
          const int edges = (x == 0 || x == n) + (y == 0 || y == n) + (z == 0 || z == n);
          EXPECT_EQ(texel(im, x, y, z, 0), red) << l << ": " << x << "," << y << "," << z;
          EXPECT_EQ(texel(im, x, y, z, 1), edges == 3  ? 200
                                           : edges > 0 ? 100
                                                       : 0)
              << l << ": " << x << "," << y << "," << z;
        }
  }
}

}  // namespace
}  // namespace softgl::state
