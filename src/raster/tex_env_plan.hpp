#pragma once
// How one texture unit combines its texel with the incoming colour (issue 4).
#include <cstdint>

namespace softgl::raster {

struct TexEnvPlan {};

}  // namespace softgl::raster
