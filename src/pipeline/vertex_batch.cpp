#include "pipeline/vertex_batch.hpp"

namespace softgl::pipeline {

void VertexBatch::clear() {
  position.clear();
  color.clear();
  normal.clear();
  secondaryColor.clear();
  fogCoord.clear();
  for (auto& t : texcoord) t.clear();
  edgeFlag.clear();
  materialIndex.clear();
  materials.clear();
  continuation = {};
}

namespace {

template <class T>
void keepElements(std::vector<T>& v, const uint32_t* idx, std::size_t count) {
  if (v.empty()) return;
  for (std::size_t k = 0; k < count; ++k) v[k] = v[idx[k]];
  v.resize(count);
}

}  // namespace

void VertexBatch::keepOnly(const uint32_t* idx, std::size_t count) {
  keepElements(position, idx, count);
  keepElements(color, idx, count);
  keepElements(normal, idx, count);
  keepElements(secondaryColor, idx, count);
  keepElements(fogCoord, idx, count);
  for (auto& t : texcoord) keepElements(t, idx, count);
  keepElements(edgeFlag, idx, count);
  if (materials.empty()) return;
  // Entry 0 stays (see materialIndex), then the kept vertices' own entries,
  // then the last one, which the vertices still to come take.
  std::vector<std::array<Material, 2>> kept{materials[0]};
  const auto keep = [&](uint32_t k) {
    kept.push_back(materials[k]);
    return static_cast<uint32_t>(kept.size() - 1);
  };
  for (std::size_t k = 0; k < count; ++k) materialIndex[k] = keep(materialIndex[idx[k]]);
  materialIndex.resize(count);
  keep(static_cast<uint32_t>(materials.size() - 1));
  materials.swap(kept);
}

}  // namespace softgl::pipeline
