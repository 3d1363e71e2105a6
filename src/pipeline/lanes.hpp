#pragma once
// Four vertices at a time: GCC vector extensions (also understood by Clang)
// over float or double. Four floats are one SSE2 register, the x86-64
// baseline, so every operation below is one instruction there; four doubles
// (the reference-precision path) are two. The vertex stages are plain
// arithmetic with selects, which these types express directly; that needs no
// run-time dispatch and no library, and the code does not depend on what the
// auto-vectorizer accepts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

// Four doubles do not fit an SSE2 register: GCC notes that passing them by
// value would change with AVX. These functions are inline and internal to
// the vertex stages, compiled with one set of flags, so the note does not
// apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace softgl::pipeline {

constexpr std::size_t kLanes = 4;

template <class T>
struct LaneTypes {
  typedef T V __attribute__((vector_size(kLanes * sizeof(T))));
};
// Four values of T; comparisons give masks (all bits set where true).
template <class T>
using V4 = typename LaneTypes<T>::V;

// Vertex counts rounded up to whole lane groups: SoA scratch arrays are this
// long, so the loops need no tail.
constexpr std::size_t roundUpLanes(std::size_t n) {
  return (n + kLanes - 1) & ~(kLanes - 1);
}

template <class T>
inline V4<T> load4(const T* p) {
  V4<T> v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class T>
inline void store4(T* p, const V4<T>& v) {
  std::memcpy(p, &v, sizeof v);
}

template <class T>
inline V4<T> splat4(T x) {
  return V4<T>{} + x;
}

// Clamp to [0,1] with NaN -> 0 (clampColor for four values of any V4).
template <class V>
inline V clamp01(const V& x) {
  const V zero{}, one = zero + 1;
  return x > zero ? (x < one ? x : one) : zero;
}

// Rows to columns: out[k][j] = in[j][k] (four vectors of four lanes).
template <class V>
inline void transpose4(const V in[4], V out[4]) {
  const V t0 = __builtin_shufflevector(in[0], in[1], 0, 4, 1, 5);
  const V t1 = __builtin_shufflevector(in[0], in[1], 2, 6, 3, 7);
  const V t2 = __builtin_shufflevector(in[2], in[3], 0, 4, 1, 5);
  const V t3 = __builtin_shufflevector(in[2], in[3], 2, 6, 3, 7);
  out[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  out[1] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  out[2] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  out[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

// Square roots, correctly rounded as std::sqrt (without its errno path).
inline V4<float> sqrt4(const V4<float>& x) {
#if defined(__SSE2__)
  return V4<float>(_mm_sqrt_ps(__m128(x)));
#else
  V4<float> r;
  for (std::size_t k = 0; k < kLanes; ++k) r[k] = std::sqrt(x[k]);
  return r;
#endif
}

inline V4<double> sqrt4(const V4<double>& x) {
  V4<double> r;
  for (std::size_t k = 0; k < kLanes; ++k) r[k] = std::sqrt(x[k]);
  return r;
}

// Whether any lane of a comparison mask is set.
template <class M>
inline bool anyLane(const M& mask) {
#if defined(__SSE2__)
  if constexpr (sizeof(M) == 16) return _mm_movemask_ps(__m128(mask)) != 0;
#endif
  bool any = false;
  for (std::size_t k = 0; k < kLanes; ++k) any = any || mask[k] != 0;
  return any;
}

}  // namespace softgl::pipeline

#pragma GCC diagnostic pop
