#pragma once
// Current raster position, pixel transfer, pixel maps and zoom (issue 5).
#include <array>

#include "raster/pixel_transfer.hpp"
#include "state/core/state_groups.hpp"

namespace softgl::state {

// GL 1.5 §2.13 and table 6.12 (initial values).
struct RasterPosition {
  std::array<float, 4> window{0.0f, 0.0f, 0.0f, 1.0f};  // x_w, y_w, z_w, w_c
  float distance = 0.0f;  // eye distance, or the fog coordinate (GL 1.4 §2.13)
  std::array<float, 4> color{1.0f, 1.0f, 1.0f, 1.0f};
  std::array<float, 4> secondaryColor{0.0f, 0.0f, 0.0f, 1.0f};
  float index = 1.0f;
  std::array<std::array<float, 4>, kMaxTextureUnits> texcoord{
      std::array<float, 4>{0.0f, 0.0f, 0.0f, 1.0f},
      {0.0f, 0.0f, 0.0f, 1.0f},
      {0.0f, 0.0f, 0.0f, 1.0f},
      {0.0f, 0.0f, 0.0f, 1.0f}};
  bool valid = true;
};

struct PixelState {
  RasterPosition rasterPos;          // GL_CURRENT_BIT
  raster::PixelTransfer transfer;    // GL_PIXEL_MODE_BIT (scale/bias/shift/maps flags, maps)
  float zoomX = 1.0f, zoomY = 1.0f;  // GL_PIXEL_MODE_BIT
};

}  // namespace softgl::state
