#pragma once
// Checks shared by every entry point's semantics.
#include "state/core/context.hpp"

namespace softgl::state {

// GL 1.5 §2.6.3: only vertex-attribute commands, glMaterial, glArrayElement,
// glEvalCoord/Point and glCallList(s) may appear between Begin and End; any
// other command there sets GL_INVALID_OPERATION and is ignored. Returns true
// if the caller must return.
inline bool rejectInsideBeginEnd(Context& ctx) {
  if (!ctx.insideBeginEnd) return false;
  ctx.setError(GL_INVALID_OPERATION);
  return true;
}

}  // namespace softgl::state
