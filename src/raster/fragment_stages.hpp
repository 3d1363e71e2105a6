#pragma once
// Selection of the span stages for a plan. Each stage is a template
// instantiation for exactly the enabled features, so the span loops contain
// no per-fragment branch on disabled state.
#include "raster/plan.hpp"
#include "raster/span.hpp"

namespace softgl::raster {

struct ChainOptions {
  bool polygonStipple = false;  // only for polygons
  bool coverage = false;        // smooth primitives: alpha times Span::coverage
  // Pixel rectangles carry the raster distance in kFog even under per-vertex
  // fog (GL_FOG_HINT FASTEST): their fog factor is computed per fragment.
  bool fogFromCoordinate = false;
};

// Appends the stages, in GL order (see fragment_stages.cpp); the first colour
// write (or a count stage) counts the fragments that passed every test. Ownership and
// scissor are not stages: primitives only emit fragments inside the clip
// rectangle (framebuffer intersected with the scissor box).
FragmentChain buildFragmentChain(const FragmentPlan& frag, const Framebuffer& fb,
                                 const ChainOptions& opts);

// Does the chain read Span::z (a depth stage is present)?
bool chainNeedsDepth(const FragmentPlan& frag, const Framebuffer& fb);
// The colour buffer the chain writes first (null: none); FragmentContext::target.
const ColorBuffer* firstDrawBuffer(const FragmentPlan& frag, const Framebuffer& fb);

}  // namespace softgl::raster
