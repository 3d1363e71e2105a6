#pragma once
// glRasterPos* and glWindowPos* (GL 1.5 §2.13): the current raster position.
#include "state/core/context.hpp"

namespace softgl::state {

// glRasterPos: the point through the vertex pipeline (transform, lighting,
// texture coordinates, clipping); valid only if it is inside the view volume
// and the user clip planes. An invalid position keeps its other values.
void rasterPos(Context& ctx, float x, float y, float z, float w);
// glWindowPos (GL 1.4): window coordinates directly, z clamped to [0,1] and
// mapped by the depth range; current colours and texture coordinates, no
// lighting or texture matrix; always valid.
void windowPos(Context& ctx, float x, float y, float z);

}  // namespace softgl::state
