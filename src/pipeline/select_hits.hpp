#pragma once
// Selection's hit flag and depth range (GL 1.5 §5.2), updated by the select
// sink with the window z of every vertex of every primitive that survives
// clipping and culling.
#include <algorithm>

namespace softgl::pipeline {

struct SelectHits {
  bool flag = false;
  float minZ = 1.0f, maxZ = 0.0f;

  void add(float z) {
    flag = true;
    minZ = std::min(minZ, z);
    maxZ = std::max(maxZ, z);
  }
  void reset() { *this = SelectHits{}; }
};

}  // namespace softgl::pipeline
