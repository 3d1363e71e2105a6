#pragma once
// Screen-space derivatives of the texture coordinates of one primitive, for
// the level of detail (GL 1.5 §3.8.8). The rasterizer fills them only while a
// texture unit is live. For triangles they are the plane gradients of c * 1/w
// (perspective) or of c (affine) for each texcoord varying c, plus the
// gradient of 1/w; the sampler turns them into dc/dx, dc/dy per fragment:
//   dc/dx = (dP/dx - c * dQ/dx) / Q,   Q = 1/w interpolated (Span::w holds 1/Q).
// Lines give the constant gradient along the segment, points none (rho = 0).
#include <array>

namespace softgl::raster {

struct TexDerivatives {
  bool perspective = false;  // Span::w holds 1/Q and qdx/qdy apply
  float qdx = 0, qdy = 0;
  std::array<float, 16> dx{}, dy{};  // per texcoord varying, kTexCoord0 + 4u + c
};

}  // namespace softgl::raster
