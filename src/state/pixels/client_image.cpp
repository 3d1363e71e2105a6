#include "state/pixels/client_image.hpp"

#include <new>

#include "state/pixels/formats.hpp"

namespace softgl::state {

namespace {

// A display list copy larger than this is refused with GL_OUT_OF_MEMORY.
constexpr std::size_t kMaxListImageBytes = std::size_t{1} << 31;

}  // namespace

PixelImage pixelImage(GLsizei w, GLsizei h, GLenum format, GLenum type, const void* data) {
  PixelImage img;
  img.data = data;
  const Context* ctx = currentContext();
  if (!ctx) return img;
  img.layout = unpackLayout(ctx->pixelStore.unpack);
  if (!ctx->lists.compiling || !data || w <= 0 || h <= 0) return img;
  std::size_t bytes = 0;
  if (type == GL_BITMAP) {
    bytes = raster::bitmapExtent(img.layout, w, h);
  } else {
    // COLOR_INDEX unpacks as one index per group, as STENCIL_INDEX does.
    const std::optional<raster::PixelFormat> f =
        format == GL_COLOR_INDEX ? raster::PixelFormat::Stencil : pixelFormatOf(format);
    const std::optional<raster::PixelType> t = pixelTypeOf(type);
    if (!f || !t) {
      img.data = nullptr;
      return img;
    }
    bytes = raster::unpackExtent(*f, *t, img.layout, w, h, 1);
  }
  img.data = nullptr;
  if (bytes > kMaxListImageBytes) {
    img.outOfMemory = true;
    return img;
  }
  try {
    const auto* p = static_cast<const uint8_t*>(data);
    auto copy = std::make_shared<const std::vector<uint8_t>>(p, p + bytes);
    img.data = copy->data();
    img.copy = std::move(copy);
  } catch (const std::bad_alloc&) {
    img.outOfMemory = true;
  }
  return img;
}

}  // namespace softgl::state
