#pragma once
// Per-batch scratch storage for the vertex stages: grows to the largest batch
// seen and stays there, never initialized (every stage writes before it
// reads), so steady-state drawing neither allocates nor clears.
#include <cstddef>
#include <memory>

#include "pipeline/lanes.hpp"

namespace softgl::pipeline {

template <class T>
class ScratchArray {
 public:
  // Room for n elements rounded up to whole lane groups; the contents are
  // unspecified afterwards.
  void ensure(std::size_t n) {
    n = roundUpLanes(n);
    if (n <= capacity_) return;
    data_.reset(new T[n]);
    capacity_ = n;
  }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  std::unique_ptr<T[]> data_;
  std::size_t capacity_ = 0;
};

// x, y, z (and w) of many vertices, one array per component.
template <class T, int kComponents>
struct SoaArrays {
  ScratchArray<T> c[kComponents];
  void ensure(std::size_t n) {
    for (auto& a : c) a.ensure(n);
  }
  T* operator[](int k) { return c[k].data(); }
  const T* operator[](int k) const { return c[k].data(); }
};

}  // namespace softgl::pipeline
