#pragma once
// A glBegin/glEnd that a display list holds whole, compiled at record time into vertex
// arrays (as Mesa's vbo_save does), so that glCallList appends the vertices to the batch in
// bulk instead of running one closure per glVertex/glColor/glNormal. The closures stay in
// the list too: where the compiled form cannot stand for them (the list called between
// glBegin and glEnd) they run instead.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "pipeline/vertex_batch.hpp"
#include "state/core/gl_types.hpp"

namespace softgl::state {

// One current attribute in a run: the vertices from `first` on were given their own value
// (values[i - first], in the batch's form); the vertices before take the value current when
// the list runs, because the run had not set the attribute yet. `last` is the value the
// run leaves current (set: the run sets the attribute at all).
template <class Stored, class Current>
struct RunAttribute {
  bool set = false;
  uint32_t first = 0;
  std::vector<Stored> values;
  Current last{};
};

struct CompiledRun {
  std::size_t firstCommand = 0;  // the list's closures [firstCommand, endCommand): glBegin ...
  std::size_t endCommand = 0;    // ... glEnd, which this run replays
  GLenum mode = GL_POINTS;
  std::vector<glm::vec4> position;
  RunAttribute<glm::vec4, glm::vec4> color;
  RunAttribute<glm::vec3, glm::vec3> normal;
  RunAttribute<glm::vec3, glm::vec4> secondaryColor;
  RunAttribute<float, float> fogCoord;
  std::array<RunAttribute<glm::vec4, glm::vec4>, pipeline::kMaxTextureUnits> texcoord;
  RunAttribute<uint8_t, bool> edgeFlag;
  RunAttribute<float, float> index;  // only `last` is used: no vertex records it

  uint32_t size() const { return static_cast<uint32_t>(position.size()); }
};

// The run being recorded while a list is compiled: opened by glBegin, closed by glEnd. It
// counts the commands it saw; any other command recorded in between (a glMaterial, a
// glCallList, glEvalCoord, glArrayElement...) leaves the count short, and the run is not
// compiled.
struct RunRecorder {
  std::optional<CompiledRun> open;
  std::size_t seen = 0;    // commands of the open run that the recorder saw
  bool broken = false;     // a command the compiled form cannot stand for
};

}  // namespace softgl::state
