#include "state/lists/list_compile.hpp"

namespace softgl::state {

namespace {

// The open run, if the recorder is collecting one.
CompiledRun* openRun(ListState& lists) {
  RunRecorder& r = lists.recorder;
  if (!r.open) return nullptr;
  ++r.seen;
  return &*r.open;
}

template <class Stored, class Current>
void set(RunAttribute<Stored, Current>& a, const CompiledRun& run, const Current& value) {
  if (!a.set) {
    a.set = true;
    a.first = run.size();
  }
  a.last = value;
}

template <class Stored, class Current>
void store(RunAttribute<Stored, Current>& a) {
  if (!a.set) return;
  if constexpr (std::is_same_v<Stored, uint8_t>) {
    a.values.push_back(a.last ? 1 : 0);
  } else {
    a.values.push_back(Stored(a.last));
  }
}

}  // namespace

void recordBegin(ListState& lists, GLenum mode) {
  RunRecorder& r = lists.recorder;
  if (r.open) {
    r.broken = true;  // glBegin inside glBegin: an error when the list runs
    ++r.seen;
    return;
  }
  if (mode > GL_POLYGON) return;  // a bad mode raises its error from the closure
  r.open.emplace();
  r.open->firstCommand = lists.pending.commands.size() - 1;
  r.open->mode = mode;
  r.seen = 1;
  r.broken = false;
}

void recordEnd(ListState& lists) {
  RunRecorder& r = lists.recorder;
  if (!openRun(lists)) return;
  const std::size_t count = lists.pending.commands.size();
  if (!r.broken && count - r.open->firstCommand == r.seen) {
    r.open->endCommand = count;
    lists.pending.runs.push_back(std::move(*r.open));
  }
  r.open.reset();
}

void recordVertex(ListState& lists, float x, float y, float z, float w) {
  CompiledRun* run = openRun(lists);
  if (!run) return;
  run->position.emplace_back(x, y, z, w);
  store(run->color);
  store(run->normal);
  store(run->secondaryColor);
  store(run->fogCoord);
  for (auto& t : run->texcoord) store(t);
  store(run->edgeFlag);
}

void recordColor(ListState& lists, float r, float g, float b, float a) {
  if (CompiledRun* run = openRun(lists)) set(run->color, *run, glm::vec4(r, g, b, a));
}

void recordNormal(ListState& lists, float x, float y, float z) {
  if (CompiledRun* run = openRun(lists)) set(run->normal, *run, glm::vec3(x, y, z));
}

void recordSecondaryColor(ListState& lists, float r, float g, float b) {
  if (CompiledRun* run = openRun(lists)) set(run->secondaryColor, *run, glm::vec4(r, g, b, 1.0f));
}

void recordFogCoord(ListState& lists, float c) {
  if (CompiledRun* run = openRun(lists)) set(run->fogCoord, *run, c);
}

void recordTexCoord(ListState& lists, int unit, float s, float t, float r, float q) {
  CompiledRun* run = openRun(lists);
  if (!run) return;
  if (unit < 0 || unit >= pipeline::kMaxTextureUnits) {
    lists.recorder.broken = true;  // GL_INVALID_ENUM when the list runs
    return;
  }
  set(run->texcoord[static_cast<std::size_t>(unit)], *run, glm::vec4(s, t, r, q));
}

void recordMultiTexCoord(ListState& lists, GLenum target, float s, float t, float r, float q) {
  if (target < GL_TEXTURE0) {
    if (openRun(lists)) lists.recorder.broken = true;
    return;
  }
  recordTexCoord(lists, static_cast<int>(target - GL_TEXTURE0), s, t, r, q);
}

void recordEdgeFlag(ListState& lists, bool flag) {
  if (CompiledRun* run = openRun(lists)) set(run->edgeFlag, *run, flag);
}

void recordIndex(ListState& lists, float c) {
  if (CompiledRun* run = openRun(lists)) set(run->index, *run, c);
}

void resetRecorder(ListState& lists) {
  lists.recorder.open.reset();
  lists.recorder.seen = 0;
  lists.recorder.broken = false;
}

}  // namespace softgl::state
