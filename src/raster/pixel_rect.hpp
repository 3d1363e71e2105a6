#pragma once
// Pixel rectangles as fragments (GL 1.5 §3.6.5 "Conversion to fragments",
// §3.7, §4.3.3): a width x height array of groups placed at (x, y) and
// zoomed; each group makes the fragments of the pixels whose centres lie in
// its zoomed rectangle (bottom and left edges included). The fragments run
// through the same span chain as primitives, so texturing, fog, the tests
// and blending apply to them; stencil rectangles are written directly.
#include <cstdint>

#include "raster/vertex.hpp"

namespace softgl::raster {

// The values of a run of groups of one row, as the draw asks for them.
struct PixelGroups {
  float* rgba = nullptr;      // 4 per group (PixelRectKind::Color)
  double* depth = nullptr;    // 1 per group, window z (PixelRectKind::Depth)
  uint32_t* index = nullptr;  // 1 per group (PixelRectKind::Stencil)
  uint8_t* keep = nullptr;    // 1 per group when PixelRectDraw::useKeep: 0 drops the group
};

// Where the groups come from (unpacked client memory, a framebuffer copy, a
// bitmap). Rows are asked for in order, each at most once per draw.
class PixelRectSource {
 public:
  // Fills groups first .. first + count - 1 of row `row` (row 0 is the
  // bottom one).
  virtual void fetch(int row, int64_t first, int count, PixelGroups& out) = 0;

 protected:
  ~PixelRectSource() = default;
};

enum class PixelRectKind : uint8_t {
  Color,     // the group's colour, the fragment's z (glDrawPixels/glCopyPixels colour)
  Depth,     // the group's z, the fragment's colour (DEPTH_COMPONENT)
  Stencil,   // the group's index into the stencil buffer, write-masked; no chain
  Constant,  // the fragment as given, where the group is kept (glBitmap)
};

struct PixelRectDraw {
  PixelRectKind kind = PixelRectKind::Color;
  double x = 0.0, y = 0.0;          // window position of group (0, 0)'s corner
  double zoomX = 1.0, zoomY = 1.0;  // glPixelZoom (1 for glBitmap)
  int width = 0, height = 0;        // groups per row, rows
  bool useKeep = false;             // the source fills PixelGroups::keep
  Vertex fragment;                  // z and varyings from the raster position
  uint32_t stencilWriteMask = 0xFFFFFFFFu;
};

}  // namespace softgl::raster
