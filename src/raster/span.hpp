#pragma once
// A horizontal run of fragments on one window row: the unit the fragment
// stages work on. Primitives fill spans (coverage, z, varyings), then the
// plan's stage chain runs over them. Structure of arrays so stage loops
// vectorize.
#include <array>
#include <cstdint>

#include "raster/framebuffer.hpp"
#include "raster/texture_derivatives.hpp"
#include "raster/texture_plan.hpp"
#include "raster/vertex.hpp"

namespace softgl::raster {

struct Span {
  static constexpr int kMax = 128;
  int x = 0, y = 0;                // window coordinates of fragment 0
  int count = 0;                   // fragments x .. x+count-1, count <= kMax
  alignas(32) uint8_t live[kMax];  // 1 while the fragment survives the stages
  alignas(32) uint32_t z[kMax];    // depth, quantized to the depth buffer's bits
  alignas(32) float w[kMax];       // scratch: 1/q for perspective division
  alignas(32) float var[kVaryingCount][kMax];
  // Filtered texel (R,G,B,A) of each live texture unit, written by the
  // sampling stage and read by the environment stage (issue 4).
  alignas(32) float texel[4][4][kMax];
  // The colour before the first environment stage, kept only when a later
  // unit's combine reads GL_PRIMARY_COLOR.
  alignas(32) float primary[4][kMax];
  // Fraction of the pixel a smooth primitive covers (only with
  // FragmentOpsPlan::coverage), and the colour kept while a fragment is
  // written to the first of two draw buffers (GL_FRONT_AND_BACK).
  alignas(32) float coverage[kMax];
  alignas(32) float savedColor[4][kMax];
  // Texture coordinate derivatives of the primitive (only while a unit is live).
  TexDerivatives texDeriv;
};

struct FragmentOpsPlan;

// What the span stages read; copied from the plan in Rasterizer::begin().
struct FragmentContext {
  Framebuffer* fb = nullptr;
  const ColorBuffer* target = nullptr;  // the draw buffer blend/logic op/write use
  const FragmentOpsPlan* ops = nullptr;
  std::array<uint32_t, 32> polygonStipple{};
  const TexturePlan* texture = nullptr;  // the rasterizer's copy of FragmentPlan::texture
  // New stencil value for each stored value, after fail / zfail / zpass, with
  // the write mask applied: the stencil stages look values up, no op switch.
  std::array<std::array<uint8_t, 256>, 3> stencilUpdate{};
  uint64_t written = 0;  // fragments that passed every test (alpha, stencil, depth)
};

using SpanStage = void (*)(FragmentContext&, Span&);

// The fragment stages of one plan, in GL order. Built once per begin().
struct FragmentChain {
  std::array<SpanStage, 24> stages{};
  int count = 0;
  void add(SpanStage s) { stages[static_cast<std::size_t>(count++)] = s; }
  void run(FragmentContext& ctx, Span& span) const {
    for (int i = 0; i < count; ++i) stages[static_cast<std::size_t>(i)](ctx, span);
  }
};

}  // namespace softgl::raster
