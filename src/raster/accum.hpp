#pragma once
// The accumulation buffer operations of glAccum (GL 1.5 §4.2.4).
#include <array>
#include <cstdint>

#include "raster/framebuffer.hpp"
#include "raster/plan.hpp"

namespace softgl::raster {

enum class AccumOp : uint8_t { Accum, Load, Return, Mult, Add };

struct AccumRequest {
  AccumOp op = AccumOp::Accum;
  float value = 0;
  bool readBack = false;             // ACCUM/LOAD read the back colour buffer
  uint8_t drawBuffers = kDrawFront;  // RETURN writes these (DrawBuffers bits)
  std::array<bool, 4> colorMask{true, true, true, true};
  RectI rect;  // the framebuffer, or its intersection with the scissor box
};

// Carries out `req` on fb's accumulation buffer; it must exist and be sized.
void accumulate(Framebuffer& fb, const AccumRequest& req);

}  // namespace softgl::raster
