#pragma once
// The fragment operations after texturing, as validate() resolved them (GL
// 1.5 §3.9-4.1): colour sum, fog, coverage, alpha test, stencil, blending,
// logic op and the colour buffers written. A disabled operation has
// enabled == false and no stage in the chain.
#include <array>
#include <cstdint>

#include "raster/framebuffer.hpp"

namespace softgl::raster {

enum class CompareFunc : uint8_t { Never, Less, Equal, LEqual, Greater, NotEqual, GEqual, Always };

enum class FogMode : uint8_t { Linear, Exp, Exp2 };

struct FogStagePlan {
  bool enabled = false;
  // true: the kFog varying already holds the fog factor f, computed per vertex
  // (GL_FOG_HINT FASTEST); false: it holds the fog coordinate c and f is
  // computed per fragment from `mode` (NICEST, DONT_CARE).
  bool perVertex = false;
  FogMode mode = FogMode::Exp;
  float start = 0, end = 1, density = 1;
  std::array<float, 3> color{};
};

struct AlphaTestPlan {
  bool enabled = false;
  CompareFunc func = CompareFunc::Always;
  float ref = 0;
};

// GL_KEEP .. GL_DECR_WRAP
enum class StencilOp : uint8_t { Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap };

struct StencilPlan {
  bool enabled = false;  // the test is on and the drawable has a stencil buffer
  CompareFunc func = CompareFunc::Always;
  uint8_t ref = 0;  // clamped to the buffer's range
  uint8_t valueMask = 0xFF, writeMask = 0xFF;
  StencilOp fail = StencilOp::Keep, zfail = StencilOp::Keep, zpass = StencilOp::Keep;
};

enum class BlendFactor : uint8_t {
  Zero,
  One,
  SrcColor,
  OneMinusSrcColor,
  DstColor,
  OneMinusDstColor,
  SrcAlpha,
  OneMinusSrcAlpha,
  DstAlpha,
  OneMinusDstAlpha,
  ConstantColor,
  OneMinusConstantColor,
  ConstantAlpha,
  OneMinusConstantAlpha,
  SrcAlphaSaturate,
};
enum class BlendEquation : uint8_t { Add, Subtract, ReverseSubtract, Min, Max };

struct BlendPlan {
  bool enabled = false;
  BlendFactor srcRGB = BlendFactor::One, dstRGB = BlendFactor::Zero;
  BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
  BlendEquation equation = BlendEquation::Add;
  std::array<float, 4> color{};  // GL_BLEND_COLOR
};

// GL_CLEAR .. GL_SET, in GL's order (the enum value minus GL_CLEAR).
enum class LogicOp : uint8_t {
  Clear,
  And,
  AndReverse,
  Copy,
  AndInverted,
  Noop,
  Xor,
  Or,
  Nor,
  Equiv,
  Invert,
  OrReverse,
  CopyInverted,
  OrInverted,
  Nand,
  Set,
};

struct FragmentOpsPlan {
  FogStagePlan fog;
  AlphaTestPlan alpha;
  StencilPlan stencil;
  BlendPlan blend;  // off while the logic op is on (GL 1.5 §4.1.8)
  bool logicOpEnabled = false;
  LogicOp logicOp = LogicOp::Copy;
  uint8_t drawBuffers = kDrawFront;  // DrawBuffers bits; kDrawNone writes no colour
};

}  // namespace softgl::raster
