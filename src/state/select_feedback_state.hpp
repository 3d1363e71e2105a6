#pragma once
// Render mode, selection name stack and buffer, feedback buffer (issue 5).
#include "state/gl_types.hpp"

namespace softgl::state {

struct SelectFeedbackState {};

}  // namespace softgl::state
