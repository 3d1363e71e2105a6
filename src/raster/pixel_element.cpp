#include "raster/pixel_element.hpp"

namespace softgl::raster {

PackedLayout packedLayout(PixelType t) {
  using T = PixelType;
  switch (t) {
    case T::UByte332:
      return {1, 3, {3, 3, 2, 0}, false};
    case T::UByte233Rev:
      return {1, 3, {3, 3, 2, 0}, true};
    case T::UShort565:
      return {2, 3, {5, 6, 5, 0}, false};
    case T::UShort565Rev:
      return {2, 3, {5, 6, 5, 0}, true};
    case T::UShort4444:
      return {2, 4, {4, 4, 4, 4}, false};
    case T::UShort4444Rev:
      return {2, 4, {4, 4, 4, 4}, true};
    case T::UShort5551:
      return {2, 4, {5, 5, 5, 1}, false};
    case T::UShort1555Rev:
      return {2, 4, {5, 5, 5, 1}, true};
    case T::UInt8888:
      return {4, 4, {8, 8, 8, 8}, false};
    case T::UInt8888Rev:
      return {4, 4, {8, 8, 8, 8}, true};
    case T::UInt1010102:
      return {4, 4, {10, 10, 10, 2}, false};
    case T::UInt2101010Rev:
      return {4, 4, {10, 10, 10, 2}, true};
    default:
      return {};
  }
}

std::size_t elementBytes(PixelType t) {
  switch (t) {
    case PixelType::UByte:
    case PixelType::Byte:
      return 1;
    case PixelType::UShort:
    case PixelType::Short:
      return 2;
    case PixelType::UInt:
    case PixelType::Int:
    case PixelType::Float:
      return 4;
    default:
      return static_cast<std::size_t>(packedLayout(t).bytes);
  }
}

}  // namespace softgl::raster
