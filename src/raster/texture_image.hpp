#pragma once
// Stored texture images as the sampler reads them. Colour texels are RGBA8
// already expanded by base format (Alpha -> (0,0,0,A), Luminance -> (L,L,L,1),
// LuminanceAlpha -> (L,L,L,A), Intensity -> (I,I,I,I), RGB -> (R,G,B,1)), so
// sampling never looks at the format; depth texels are floats in [0,1].
// Rows run bottom up, images front to back; the border is part of the store.
#include <cstdint>
#include <vector>

namespace softgl::raster {

struct TexelStore {
  std::vector<uint8_t> rgba;  // 4 bytes a texel (colour formats)
  std::vector<float> depth;   // 1 float a texel (depth formats)
};

// One level of one face as a sampler sees it. width/height/depth exclude the
// border; texel (i, j, k), i in [-border, width + border), is at
// ((k + border) * rowsPerImage + j + border) * stride + i + border.
struct TexLevel {
  const uint8_t* rgba = nullptr;
  const float* depthTexels = nullptr;
  int width = 0, height = 0, depth = 0;
  int border = 0;
  int stride = 0;                // texels a row, border included
  int rowsPerImage = 0;          // rows an image, border included
  float fw = 0, fh = 0, fd = 0;  // width, height, depth as floats (u = s * fw)
};

}  // namespace softgl::raster
