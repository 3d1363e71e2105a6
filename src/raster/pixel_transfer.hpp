#pragma once
// Pixel transfer (GL 1.5 §3.6.5): scale and bias, index shift and offset and
// the pixel maps, applied to groups already unpacked to float RGBA, depth or
// indices. One path for glDrawPixels, glCopyPixels, glReadPixels and texture
// images. The imaging subset (colour tables, convolution, colour matrix,
// histogram, minmax) is not implemented.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace softgl::raster {

// GL_MAX_PIXEL_MAP_TABLE.
inline constexpr int kMaxPixelMapTable = 256;

// The ten maps in GL_PIXEL_MAP_I_TO_I .. GL_PIXEL_MAP_A_TO_A order.
enum class PixelMapId : uint8_t { IToI, SToS, IToR, IToG, IToB, IToA, RToR, GToG, BToB, AToA };
inline constexpr std::size_t kPixelMapCount = 10;

// The modes (glPixelTransfer state): what GL_PIXEL_MODE_BIT saves.
struct PixelTransferModes {
  std::array<float, 4> scale{1.0f, 1.0f, 1.0f, 1.0f};  // RED..ALPHA_SCALE
  std::array<float, 4> bias{};                         // RED..ALPHA_BIAS
  float depthScale = 1.0f, depthBias = 0.0f;
  int indexShift = 0, indexOffset = 0;
  bool mapColor = false, mapStencil = false;
};

// The modes and the maps (glPixelMap state, not saved by glPushAttrib).
struct PixelTransfer : PixelTransferModes {
  // Each map holds 1 to kMaxPixelMapTable entries; initially one 0.
  // Colour maps hold [0,1] values, index maps integers stored as floats.
  std::array<std::vector<float>, kPixelMapCount> maps{std::vector<float>{0.0f},
                                                      {0.0f},
                                                      {0.0f},
                                                      {0.0f},
                                                      {0.0f},
                                                      {0.0f},
                                                      {0.0f},
                                                      {0.0f},
                                                      {0.0f},
                                                      {0.0f}};

  const std::vector<float>& map(PixelMapId id) const { return maps[static_cast<std::size_t>(id)]; }
  // True when transferColor changes nothing: the path may skip it.
  bool colorIsIdentity() const;
};

// RGBA groups: scale and bias, then (GL_MAP_COLOR) each component clamped to
// [0,1] and looked up in its X_TO_X map at round(c * (size - 1)).
void transferColor(const PixelTransfer& t, float* rgba, std::size_t pixels);
// Depth: scale and bias (the caller clamps to [0,1] when it stores).
void transferDepth(const PixelTransfer& t, float* depth, std::size_t count);
// Indices: shifted (left for a positive shift) and offset; stencil indices
// then go through GL_PIXEL_MAP_S_TO_S (index masked by size - 1) when
// mapStencil. Our contexts are RGBA, so colour indices never meet I_TO_I:
// they become colours through indexToRgba.
void transferIndex(const PixelTransfer& t, bool stencil, uint32_t* index, std::size_t count);
// Colour indices in an RGBA context (after transferIndex): RGBA from the
// I_TO_R/G/B/A maps, the index masked by each map's size - 1.
void indexToRgba(const PixelTransfer& t, const uint32_t* index, std::size_t count, float* rgba);
// Both for colour index groups in an RGBA context (glDrawPixels and texture
// images of GL_COLOR_INDEX, §3.6.5): shift and offset, then the I_TO_* maps,
// whatever GL_MAP_COLOR says. `index` is changed.
void colorIndexToRgba(const PixelTransfer& t, uint32_t* index, std::size_t count, float* rgba);

}  // namespace softgl::raster
