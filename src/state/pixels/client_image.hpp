#pragma once
// The client image of glDrawPixels/glBitmap: the caller's memory and the
// unpack state at call time, or, while a display list is compiled, a copy of
// the bytes the unpack reads (GL 1.5 §5.4: pixel data is unpacked when the
// command is compiled).
#include <cstdint>
#include <memory>
#include <vector>

#include "raster/pixel_unpack.hpp"
#include "state/core/context.hpp"

namespace softgl::state {

struct PixelImage {
  const void* data = nullptr;
  raster::UnpackLayout layout;
  std::shared_ptr<const std::vector<uint8_t>> copy;  // owns `data` in a display list
  bool outOfMemory = false;                          // the copy could not be made
};

// For a w x h rectangle of format/type (GL_BITMAP for bitmaps). Invalid
// enums copy nothing: the command reports them when it runs.
PixelImage pixelImage(GLsizei w, GLsizei h, GLenum format, GLenum type, const void* data);

}  // namespace softgl::state
