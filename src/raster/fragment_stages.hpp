#pragma once
// Selection of the span stages for a plan. Each stage is a template
// instantiation for exactly the enabled features, so the span loops contain
// no per-fragment branch on disabled state.
#include "raster/plan.hpp"
#include "raster/span.hpp"

namespace softgl::raster {

struct ChainOptions {
  bool polygonStipple = false;  // only for polygons
};

// Appends the stages, in GL order: polygon stipple -> depth test -> colour
// mask and write (which also counts the surviving fragments). Ownership and
// scissor are not stages: primitives only emit fragments inside the clip
// rectangle (framebuffer intersected with the scissor box).
FragmentChain buildFragmentChain(const FragmentPlan& frag, const Framebuffer& fb,
                                 const ChainOptions& opts);

// Does the chain read Span::z (a depth stage is present)?
bool chainNeedsDepth(const FragmentPlan& frag, const Framebuffer& fb);

}  // namespace softgl::raster
