#pragma once
// Display lists: a list is a sequence of recorded commands. Each command is a
// closure over copies of its arguments (pointers are dereferenced at record
// time, as GL requires), executed against the context when the list is called.
#include <functional>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "state/core/gl_types.hpp"
#include "state/lists/compiled_run.hpp"

namespace softgl::state {

class Context;
using ListCommand = std::function<void(Context&)>;

// `runs` (in command order) stand for the glBegin/glEnd runs among `commands` that were
// recorded whole; glCallList replays them instead of their closures.
struct DisplayList {
  std::vector<ListCommand> commands;
  std::vector<CompiledRun> runs;
};

// Defined lists, shared between contexts created with a share context
// (OSMesaCreateContextExt's sharelist, GLX share lists), which may be current
// in different threads: every access to `lists` holds `mutex`. A list is held
// by pointer, so that a glCallList keeps running it after another context
// replaced or deleted it. A name from glGenLists maps to null (an empty list).
struct ListTable {
  std::mutex mutex;
  std::unordered_map<GLuint, std::shared_ptr<const DisplayList>> lists;
};

struct ListState {
  std::shared_ptr<ListTable> table = std::make_shared<ListTable>();
  bool compiling = false;
  GLenum compileMode = GL_COMPILE;  // GL_COMPILE or GL_COMPILE_AND_EXECUTE
  GLuint compilingName = 0;
  DisplayList pending;  // list under construction; replaces the old one at glEndList
  GLuint base = 0;      // glListBase
  int callDepth = 0;    // nesting of glCallList, limited to kMaxListNesting
  RunRecorder recorder;  // the glBegin/glEnd being compiled into `pending.runs`
  // false: glCallList runs every closure, compiled runs too (tests compare the two paths).
  bool replayRuns = true;
};

}  // namespace softgl::state
