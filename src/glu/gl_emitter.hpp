#pragma once
// The Emitter that draws: forwards the quadric stream to immediate-mode GL.
#include "glu/quadric_geometry.hpp"

namespace softgl::glu {

class GlEmitter final : public Emitter {
 public:
  void begin(GLenum mode) override;
  void end() override;
  void normal(float x, float y, float z) override;
  void texCoord(float s, float t) override;
  void vertex(float x, float y, float z) override;
};

}  // namespace softgl::glu
