#pragma once
// A test Emitter: records the quadric stream as primitives of full vertices
// (position, current normal, current texture coordinate), and turns them into
// the triangles GL would draw, to check winding against the normals.
#include <GL/gl.h>

#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "glu/quadric_geometry.hpp"

namespace softgl::glu::test {

struct RecordedVertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 texCoord;
};

struct RecordedPrimitive {
  GLenum mode;
  std::vector<RecordedVertex> vertices;
};

struct Triangle {
  RecordedVertex a, b, c;
  // Counterclockwise geometric normal (not normalized); zero when degenerate.
  glm::vec3 faceNormal() const {
    return glm::cross(b.position - a.position, c.position - a.position);
  }
};

class RecordingEmitter final : public Emitter {
 public:
  std::vector<RecordedPrimitive> primitives;
  int normalsOutsideBegin = 0;
  bool open = false;
  bool nested = false;  // begin inside begin, or end without begin

  void begin(GLenum mode) override {
    nested |= open;
    open = true;
    primitives.push_back({mode, {}});
  }
  void end() override {
    nested |= !open;
    open = false;
  }
  void normal(float x, float y, float z) override {
    current.normal = {x, y, z};
    if (!open) ++normalsOutsideBegin;
  }
  void texCoord(float s, float t) override { current.texCoord = {s, t}; }
  void vertex(float x, float y, float z) override {
    current.position = {x, y, z};
    if (open) primitives.back().vertices.push_back(current);
  }

  std::size_t vertexCount() const {
    std::size_t n = 0;
    for (const auto& p : primitives) n += p.vertices.size();
    return n;
  }
  int count(GLenum mode) const {
    int n = 0;
    for (const auto& p : primitives) n += p.mode == mode;
    return n;
  }

  // The triangles of every filled primitive, in GL's vertex order (GL 1.5 §2.6.1).
  std::vector<Triangle> triangles() const {
    std::vector<Triangle> out;
    for (const auto& p : primitives) {
      const auto& v = p.vertices;
      const std::size_t n = v.size();
      switch (p.mode) {
        case GL_TRIANGLE_FAN:
          for (std::size_t i = 2; i < n; ++i) out.push_back({v[0], v[i - 1], v[i]});
          break;
        case GL_QUAD_STRIP:
          // Quad i is v[2i], v[2i+1], v[2i+3], v[2i+2].
          for (std::size_t i = 0; i + 3 < n; i += 2) {
            out.push_back({v[i], v[i + 1], v[i + 3]});
            out.push_back({v[i], v[i + 3], v[i + 2]});
          }
          break;
        case GL_TRIANGLES:
          for (std::size_t i = 0; i + 2 < n; i += 3) out.push_back({v[i], v[i + 1], v[i + 2]});
          break;
        default:
          break;
      }
    }
    return out;
  }

 private:
  RecordedVertex current{{0, 0, 0}, {0, 0, 1}, {0, 0}};
};

}  // namespace softgl::glu::test
