#pragma once
// Per-unit texture coordinate generation and texture matrices for the vertex stage (issue 4).
#include <cstdint>

namespace softgl::pipeline {

struct TexCoordPlan {};

}  // namespace softgl::pipeline
