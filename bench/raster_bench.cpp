// Fill rate of the rasterizer: a smooth-shaded, depth-tested (GL_LEQUAL, depth
// writes on) triangle covering half of a 640x480 RGBA8 buffer with 24-bit depth.
#include <benchmark/benchmark.h>

#include <vector>

#include "raster/rasterizer.hpp"

namespace {

using namespace softgl::raster;

Vertex corner(float x, float y, float z, float r, float g, float b) {
  Vertex v;
  v.x = x;
  v.y = y;
  v.z = z;
  v.invW = 1.0f / (1.0f + z);
  v.v[kColorR] = r;
  v.v[kColorG] = g;
  v.v[kColorB] = b;
  v.v[kColorA] = 1;
  return v;
}

void fill(benchmark::State& state, bool perspective) {
  constexpr int W = 640, H = 480;
  std::vector<uint8_t> color(W * H * 4);
  Framebuffer fb;
  fb.color = {color.data(), W, H, W * 4, true, ColorFormat::RGBA8, true};
  fb.depth.bits = 24;
  fb.resizeAncillary();
  ClearRequest cr;
  cr.depth = true;
  clear(fb, cr);
  PrimitivePlan pp;
  pp.perspective = perspective;
  FragmentPlan fp;
  fp.depthTest = true;
  fp.depthFunc = CompareFunc::LEqual;
  Rasterizer r;
  r.begin(pp, fp, fb);
  const Vertex a = corner(0, 0, 0.2f, 1, 0, 0), b = corner(W, 0, 0.5f, 0, 1, 0),
               c = corner(0, H, 0.8f, 0, 0, 1);
  for (auto _ : state) r.triangle(a, b, c, 0);
  state.SetItemsProcessed(static_cast<int64_t>(r.fragmentsWritten()));
  state.counters["fragments/draw"] =
      static_cast<double>(r.fragmentsWritten()) / static_cast<double>(state.iterations());
}

void BM_FillSmoothDepthPerspective(benchmark::State& s) { fill(s, true); }
void BM_FillSmoothDepthLinear(benchmark::State& s) { fill(s, false); }
BENCHMARK(BM_FillSmoothDepthPerspective);
BENCHMARK(BM_FillSmoothDepthLinear);

}  // namespace

BENCHMARK_MAIN();
