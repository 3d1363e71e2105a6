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
  continuesStrip = false;
}

}  // namespace softgl::pipeline
