#pragma once
// glMap1/glMap2 evaluators and the map grids (GL 1.5 §5.1, table 6.31).
#include <array>
#include <vector>

#include "state/core/gl_types.hpp"

namespace softgl::state {

constexpr int kMaxEvalOrder = 30;  // GL_MAX_EVAL_ORDER, as Mesa
// Indexed as the enums are ordered: target - GL_MAP1_COLOR_4 (or GL_MAP2_COLOR_4).
enum EvalTarget : int {
  kEvalColor4 = 0,
  kEvalIndex,
  kEvalNormal,
  kEvalTexCoord1,
  kEvalTexCoord2,
  kEvalTexCoord3,
  kEvalTexCoord4,
  kEvalVertex3,
  kEvalVertex4,
  kEvalTargets,
};

// Control points are kept as float (what glGetMap returns); evaluation runs in double.
struct Map1 {
  int order = 1;
  float u1 = 0, u2 = 1;
  std::vector<float> points;  // order x components, tightly packed
};

struct Map2 {
  int uorder = 1, vorder = 1;
  float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  std::vector<float> points;  // uorder x vorder x components, u major
};

// The GL_EVAL_BIT state that is not an enable.
struct EvalAttribs {
  bool autoNormal = false;
  std::array<bool, kEvalTargets> map1Enabled{};
  std::array<bool, kEvalTargets> map2Enabled{};
  int grid1n = 1;
  float grid1u1 = 0, grid1u2 = 1;
  int grid2un = 1, grid2vn = 1;
  float grid2u1 = 0, grid2u2 = 1, grid2v1 = 0, grid2v2 = 1;
};

struct EvaluatorState {
  EvaluatorState();  // each map holds its initial control point (table 5.1)
  std::array<Map1, kEvalTargets> map1;
  std::array<Map2, kEvalTargets> map2;
  EvalAttribs attribs;
};

}  // namespace softgl::state
