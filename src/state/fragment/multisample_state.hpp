#pragma once
// Multisample state (GL 1.5 §3.2.1, §4.1.3, table 6.13).
//
// Our framebuffers are single-sample: GL_SAMPLE_BUFFERS is 0. The
// specification then makes multisample rasterization and the coverage
// operations no-ops: §3.2.1 uses multisample rasterization only "if
// MULTISAMPLE is enabled and the value of SAMPLE_BUFFERS is one", and §4.1.3
// skips SAMPLE_ALPHA_TO_COVERAGE, SAMPLE_ALPHA_TO_ONE and SAMPLE_COVERAGE
// when SAMPLE_BUFFERS is zero. So this state is kept, queried, pushed and
// popped, and no stage reads it.
#include "state/core/gl_types.hpp"

namespace softgl::state {

struct MultisampleState {
  bool multisample = true;  // GL_MULTISAMPLE starts enabled
  bool alphaToCoverage = false;
  bool alphaToOne = false;
  bool sampleCoverage = false;
  float coverageValue = 1.0f;  // GL_SAMPLE_COVERAGE_VALUE, clamped to [0, 1]
  bool coverageInvert = false;
};

}  // namespace softgl::state
