#pragma once
// Compiling glBegin/glEnd runs while a display list is recorded (state/lists/compiled_run.hpp):
// api::listed tells the recorder of every command it appended.
#include <type_traits>

#include "state/core/context.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {

void recordBegin(ListState& lists, GLenum mode);
void recordEnd(ListState& lists);
void recordVertex(ListState& lists, float x, float y, float z, float w);
void recordColor(ListState& lists, float r, float g, float b, float a);
void recordNormal(ListState& lists, float x, float y, float z);
void recordSecondaryColor(ListState& lists, float r, float g, float b);
void recordFogCoord(ListState& lists, float c);
void recordTexCoord(ListState& lists, int unit, float s, float t, float r, float q);
void recordMultiTexCoord(ListState& lists, GLenum target, float s, float t, float r, float q);
void recordEdgeFlag(ListState& lists, bool flag);
void recordIndex(ListState& lists, float c);
// glEndList (a run still open is dropped: its glEnd is not in this list) and glNewList.
void resetRecorder(ListState& lists);

template <auto F, auto G>
constexpr bool isCommand() {
  if constexpr (std::is_same_v<decltype(F), decltype(G)>) {
    return F == G;
  } else {
    return false;
  }
}

// After api::listed appended the closure of F(args...) to the list being compiled. Commands
// other than these are not seen, which keeps a run around them from being compiled.
template <auto F, typename... Args>
void noteRecorded(ListState& lists, Args... args) {
  if constexpr (isCommand<F, &begin>()) {
    recordBegin(lists, args...);
  } else if constexpr (isCommand<F, &end>()) {
    recordEnd(lists, args...);
  } else if constexpr (isCommand<F, &vertex>()) {
    recordVertex(lists, args...);
  } else if constexpr (isCommand<F, &color>()) {
    recordColor(lists, args...);
  } else if constexpr (isCommand<F, &normal>()) {
    recordNormal(lists, args...);
  } else if constexpr (isCommand<F, &secondaryColor>()) {
    recordSecondaryColor(lists, args...);
  } else if constexpr (isCommand<F, &fogCoord>()) {
    recordFogCoord(lists, args...);
  } else if constexpr (isCommand<F, &texCoord>()) {
    recordTexCoord(lists, args...);
  } else if constexpr (isCommand<F, &multiTexCoord>()) {
    recordMultiTexCoord(lists, args...);
  } else if constexpr (isCommand<F, &edgeFlag>()) {
    recordEdgeFlag(lists, args...);
  } else if constexpr (isCommand<F, &index>()) {
    recordIndex(lists, args...);
  }
}

}  // namespace softgl::state
