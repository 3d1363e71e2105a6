#pragma once
// Evaluators (GL 1.5 §5.1): map definition and queries, grids, and the
// evaluation commands, which feed vertices into the ordinary vertex path.
#include <vector>

#include "state/core/context.hpp"

namespace softgl::state {

// Components of a control point for glMap1/glMap2 `target` (1D or 2D as
// `dims` says), 0 if the target is not one of them.
int evalComponents(GLenum target, int dims);

// The control points glMap1/glMap2 read, as floats, tightly packed; empty when
// the arguments are invalid (the command then only raises its error). Entry
// points copy them before a display list records the command.
template <typename T>
std::vector<float> copyMap1Points(GLenum target, GLint stride, GLint order, const T* points);
template <typename T>
std::vector<float> copyMap2Points(GLenum target, GLint ustride, GLint uorder, GLint vstride,
                                  GLint vorder, const T* points);

void map1(Context& ctx, GLenum target, float u1, float u2, GLint stride, GLint order,
          const std::vector<float>& points);
void map2(Context& ctx, GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1,
          float v2, GLint vstride, GLint vorder, const std::vector<float>& points);
void mapGrid1(Context& ctx, GLint n, float u1, float u2);
void mapGrid2(Context& ctx, GLint un, float u1, float u2, GLint vn, float v1, float v2);

void evalCoord1(Context& ctx, double u);
void evalCoord2(Context& ctx, double u, double v);
void evalPoint1(Context& ctx, GLint i);
void evalPoint2(Context& ctx, GLint i, GLint j);
void evalMesh1(Context& ctx, GLenum mode, GLint i1, GLint i2);
void evalMesh2(Context& ctx, GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2);

// glGetMap{d,f,i}v's values (empty after an error); glGetMapiv rounds them.
std::vector<double> getMap(Context& ctx, GLenum target, GLenum query);

}  // namespace softgl::state
