#pragma once
// The per-vertex fog coordinate source and per-vertex fog evaluation (issue 5).
#include <cstdint>

namespace softgl::pipeline {

struct FogPlan {};

}  // namespace softgl::pipeline
