// Logical operation (GL 1.5 §4.1.10) on the fixed-point values of source and
// destination. The result goes back into the colour varyings as an exact
// k / (2^bits - 1), which the write stage stores (under the colour mask)
// as k again.
#include "raster/color_format.hpp"
#include "raster/fragment_ops_stages.hpp"
#include "raster/framebuffer_access.hpp"

namespace softgl::raster {
namespace {

template <LogicOp Op>
inline uint32_t logicOf(uint32_t s, uint32_t d) {
  using L = LogicOp;
  if constexpr (Op == L::Clear) return 0;
  if constexpr (Op == L::And) return s & d;
  if constexpr (Op == L::AndReverse) return s & ~d;
  if constexpr (Op == L::Copy) return s;
  if constexpr (Op == L::AndInverted) return ~s & d;
  if constexpr (Op == L::Noop) return d;
  if constexpr (Op == L::Xor) return s ^ d;
  if constexpr (Op == L::Or) return s | d;
  if constexpr (Op == L::Nor) return ~(s | d);
  if constexpr (Op == L::Equiv) return ~(s ^ d);
  if constexpr (Op == L::Invert) return ~d;
  if constexpr (Op == L::OrReverse) return s | ~d;
  if constexpr (Op == L::CopyInverted) return ~s;
  if constexpr (Op == L::OrInverted) return ~s | d;
  if constexpr (Op == L::Nand) return ~(s & d);
  return ~0u;
}

// Channel maxima (2^bits - 1) of the fixed-point formats; 255 for alpha that
// the format lacks (never stored).
template <ColorFormat F>
constexpr std::array<uint32_t, 4> channelMax() {
  if constexpr (F == ColorFormat::RGB565) return {31, 63, 31, 255};
  return {255, 255, 255, 255};
}

template <ColorFormat F>
inline std::array<uint32_t, 4> loadUnorm(const uint8_t* p) {
  if constexpr (F == ColorFormat::RGB565) {
    uint16_t v = 0;
    std::memcpy(&v, p, 2);
    return {uint32_t{v} >> 11, (uint32_t{v} >> 5) & 63u, uint32_t{v} & 31u, 255};
  } else {
    constexpr auto off = byteOffsets(F);
    std::array<uint32_t, 4> c{};
    for (std::size_t i = 0; i < 4; ++i) c[i] = off[i] >= 0 ? p[off[i]] : 255u;
    return c;
  }
}

template <ColorFormat F, LogicOp Op>
void logicOpStage(FragmentContext& ctx, Span& s) {
  constexpr auto kMax = channelMax<F>();
  const uint8_t* p =
      pixelRow(*ctx.target, s.y) + static_cast<std::ptrdiff_t>(s.x) * bytesPerPixel(F);
  for (int i = 0; i < s.count; ++i, p += bytesPerPixel(F)) {
    if (!s.live[i]) continue;
    const std::array<uint32_t, 4> d = loadUnorm<F>(p);
    for (std::size_t c = 0; c < 4; ++c) {
      float& v = s.var[kColorR + static_cast<int>(c)][i];
      const auto src = static_cast<uint32_t>(clamp01(v) * static_cast<float>(kMax[c]) + 0.5f);
      const uint32_t r = logicOf<Op>(src, d[c]) & kMax[c];
      v = static_cast<float>(r) / static_cast<float>(kMax[c]);
    }
  }
}

template <ColorFormat F, std::size_t... I>
constexpr std::array<SpanStage, sizeof...(I)> logicTable(std::index_sequence<I...>) {
  return {&logicOpStage<F, static_cast<LogicOp>(I)>...};
}

}  // namespace

SpanStage logicOpStageFor(ColorFormat format, LogicOp op) {
  return withFormat(format, [&](auto f) -> SpanStage {
    constexpr ColorFormat F = decltype(f)::value;
    // GL 1.5 has no floating-point colour buffers; OSMesa's float buffers take
    // no logic op (as GL 3.0 later specified for float buffers).
    if constexpr (F == ColorFormat::RGBA32F) {
      return nullptr;
    } else {
      constexpr auto table = logicTable<F>(std::make_index_sequence<16>{});
      return table[static_cast<std::size_t>(op) & 15u];
    }
  });
}

}  // namespace softgl::raster
