#pragma once
// All texture state: objects and bindings (object_state.hpp) and the
// per-unit environment and coordinate generation (env_state.hpp).
#include "state/texture/env_state.hpp"
#include "state/texture/object_state.hpp"

namespace softgl::state {

struct TextureState {
  TextureObjectState objects;
  TextureEnvState env;
};

}  // namespace softgl::state
