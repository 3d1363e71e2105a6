#pragma once
// All texture state: objects and bindings (texture_objects.hpp) and the
// per-unit environment and coordinate generation (texture_env_state.hpp).
#include "state/texture_env_state.hpp"
#include "state/texture_objects.hpp"

namespace softgl::state {

struct TextureState {
  TextureObjectState objects;
  TextureEnvState env;
};

}  // namespace softgl::state
