// GLU's 16-bit working form of client images (GLU 1.3 §3.1). The component
// conversions are libGLU's, so that gluScaleImage and the mipmap builders
// give the same bytes: 8-bit values widen by 257 (signed by 516), 16-bit
// values stay (signed doubled), 32-bit values keep their high half, floats
// scale by 65535; packing narrows by the inverse shifts.
#include "glu/image_store.hpp"

#include <array>
#include <cmath>
#include <cstring>

namespace softgl::glu {

std::size_t alignRow(std::size_t bytes, GLint alignment) {
  const auto a = static_cast<std::size_t>(alignment);
  return bytes % a ? bytes + a - bytes % a : bytes;
}

namespace {

PixelStoreModes modes(bool pack) {
  PixelStoreModes m;
  GLint v = 0;
  glGetIntegerv(pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, &m.alignment);
  glGetIntegerv(pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH, &m.rowLength);
  glGetIntegerv(pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS, &m.skipRows);
  glGetIntegerv(pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS, &m.skipPixels);
  glGetIntegerv(pack ? GL_PACK_IMAGE_HEIGHT : GL_UNPACK_IMAGE_HEIGHT, &m.imageHeight);
  glGetIntegerv(pack ? GL_PACK_SKIP_IMAGES : GL_UNPACK_SKIP_IMAGES, &m.skipImages);
  glGetIntegerv(pack ? GL_PACK_SWAP_BYTES : GL_UNPACK_SWAP_BYTES, &v);
  m.swapBytes = v != 0;
  glGetIntegerv(pack ? GL_PACK_LSB_FIRST : GL_UNPACK_LSB_FIRST, &v);
  m.lsbFirst = v != 0;
  if (m.alignment < 1) m.alignment = 1;
  return m;
}

// float -> GLushort as the C conversion on x86-64 gives it: truncation
// through a 32-bit integer (out-of-range values wrap instead of trapping).
uint16_t toUshort(double f) {
  if (!(f > -2147483648.0 && f < 2147483648.0)) return 0;
  return static_cast<uint16_t>(static_cast<int32_t>(f));
}

// Bytes per image row with the alignment padding.
std::size_t rowBytes(const PixelStoreModes& m, GLint w, std::size_t groupBytes) {
  const std::size_t groups = static_cast<std::size_t>(m.rowLength > 0 ? m.rowLength : w);
  return alignRow(groups * groupBytes, m.alignment);
}

// GL_BITMAP rows: one bit per component, padded to the alignment.
std::size_t bitmapRowBytes(const PixelStoreModes& m, GLint w, int comps) {
  const std::size_t groups = static_cast<std::size_t>(m.rowLength > 0 ? m.rowLength : w);
  return alignRow((groups * static_cast<std::size_t>(comps) + 7) / 8, m.alignment);
}

}  // namespace

PackedLayout packedLayout(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2:
      return {1, 3, {{{5, 3}, {2, 3}, {0, 2}, {0, 0}}}};
    case GL_UNSIGNED_BYTE_2_3_3_REV:
      return {1, 3, {{{0, 3}, {3, 3}, {6, 2}, {0, 0}}}};
    case GL_UNSIGNED_SHORT_5_6_5:
      return {2, 3, {{{11, 5}, {5, 6}, {0, 5}, {0, 0}}}};
    case GL_UNSIGNED_SHORT_5_6_5_REV:
      return {2, 3, {{{0, 5}, {5, 6}, {11, 5}, {0, 0}}}};
    case GL_UNSIGNED_SHORT_4_4_4_4:
      return {2, 4, {{{12, 4}, {8, 4}, {4, 4}, {0, 4}}}};
    case GL_UNSIGNED_SHORT_4_4_4_4_REV:
      return {2, 4, {{{0, 4}, {4, 4}, {8, 4}, {12, 4}}}};
    case GL_UNSIGNED_SHORT_5_5_5_1:
      return {2, 4, {{{11, 5}, {6, 5}, {1, 5}, {0, 1}}}};
    case GL_UNSIGNED_SHORT_1_5_5_5_REV:
      return {2, 4, {{{0, 5}, {5, 5}, {10, 5}, {15, 1}}}};
    case GL_UNSIGNED_INT_8_8_8_8:
      return {4, 4, {{{24, 8}, {16, 8}, {8, 8}, {0, 8}}}};
    case GL_UNSIGNED_INT_8_8_8_8_REV:
      return {4, 4, {{{0, 8}, {8, 8}, {16, 8}, {24, 8}}}};
    case GL_UNSIGNED_INT_10_10_10_2:
      return {4, 4, {{{22, 10}, {12, 10}, {2, 10}, {0, 2}}}};
    case GL_UNSIGNED_INT_2_10_10_10_REV:
      return {4, 4, {{{0, 10}, {10, 10}, {20, 10}, {30, 2}}}};
    default:
      return {};
  }
}

int elementBytes(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
      return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
      return 4;
    default:
      return packedLayout(type).bytes;
  }
}

uint32_t loadUnsigned(const uint8_t* p, int bytes, bool swap) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) {
    const uint8_t b = p[swap ? bytes - 1 - i : i];
    v |= uint32_t{b} << (8 * i);  // little-endian host order (x86-64, as built)
  }
  return v;
}

void storeUnsigned(uint8_t* p, int bytes, bool swap, uint32_t v) {
  for (int i = 0; i < bytes; ++i) p[swap ? bytes - 1 - i : i] = uint8_t(v >> (8 * i));
}

uint32_t shoveComponent(GLenum type, float c, uint32_t max) {
  if (type == GL_UNSIGNED_SHORT_5_6_5_REV || type == GL_UNSIGNED_BYTE_2_3_3_REV)
    return static_cast<uint32_t>(double{c} * double(max) + 0.5);
  return static_cast<uint32_t>(double(c * float(max)) + 0.5);
}

PixelStoreModes currentUnpackModes() {
  return modes(false);
}
PixelStoreModes currentPackModes() {
  return modes(true);
}

bool legalFormat(GLenum format) {
  switch (format) {
    case GL_COLOR_INDEX:
    case GL_STENCIL_INDEX:
    case GL_DEPTH_COMPONENT:
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_ALPHA:
    case GL_RGB:
    case GL_RGBA:
    case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA:
    case GL_BGR:
    case GL_BGRA:
      return true;
    default:
      return false;
  }
}

bool isPackedType(GLenum type) {
  return packedLayout(type).bytes != 0;
}

bool legalType(GLenum type) {
  return type == GL_BITMAP || elementBytes(type) != 0;
}

bool legalFormatForType(GLenum format, GLenum type) {
  if (!isPackedType(type)) return true;
  if (packedLayout(type).count == 3) return format == GL_RGB;
  return format == GL_RGBA || format == GL_BGRA;
}

bool isIndexFormat(GLenum format) {
  return format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX;
}

int componentsOf(GLenum format) {
  switch (format) {
    case GL_RGB:
    case GL_BGR:
      return 3;
    case GL_LUMINANCE_ALPHA:
      return 2;
    case GL_RGBA:
    case GL_BGRA:
      return 4;
    default:
      return 1;
  }
}

void unpackImage(const PixelStoreModes& m, GLint w, GLint h, GLenum format, GLenum type,
                 const void* data, uint16_t* out) {
  const int comps = componentsOf(format);
  const bool index = isIndexFormat(format);
  const auto* base = static_cast<const uint8_t*>(data);
  const std::size_t perRow = static_cast<std::size_t>(w) * static_cast<std::size_t>(comps);
  if (type == GL_BITMAP) {
    const std::size_t row = bitmapRowBytes(m, w, comps);
    const std::size_t skipBits = static_cast<std::size_t>(m.skipPixels) * std::size_t(comps);
    for (GLint y = 0; y < h; ++y) {
      const uint8_t* p = base + static_cast<std::size_t>(m.skipRows + y) * row + skipBits / 8;
      std::size_t bit = skipBits % 8;
      for (std::size_t e = 0; e < perRow; ++e) {
        const bool on = *p & (1u << (m.lsbFirst ? bit : 7 - bit));
        *out++ = on ? (index ? 1 : 65535) : 0;
        if (++bit == 8) bit = 0, ++p;
      }
    }
    return;
  }
  const PackedLayout packed = packedLayout(type);
  const int elem = elementBytes(type);
  // libGLU reads packed pixels through its swap macros, which assemble them
  // in the host's (little-endian) order: it never swaps them on the way in,
  // only on the way out.
  const bool swap = m.swapBytes && elem > 1 && !packed.bytes;
  const std::size_t groupBytes = static_cast<std::size_t>(packed.bytes ? elem : elem * comps);
  const std::size_t row = rowBytes(m, w, groupBytes);
  const std::size_t elems = packed.bytes ? static_cast<std::size_t>(w) : perRow;
  for (GLint y = 0; y < h; ++y) {
    const uint8_t* p = base + static_cast<std::size_t>(m.skipRows + y) * row +
                       static_cast<std::size_t>(m.skipPixels) * groupBytes;
    for (std::size_t e = 0; e < elems; ++e, p += elem) {
      const uint32_t u = loadUnsigned(p, elem, swap);
      if (packed.bytes) {
        for (int k = 0; k < packed.count; ++k) {
          const auto [shift, bits] = packed.field[std::size_t(k)];
          const uint32_t max = (1u << bits) - 1;
          const float c = static_cast<float>(double((u >> shift) & max) / double(max));
          *out++ = toUshort(double{c * 65535.0f});
        }
        continue;
      }
      switch (type) {
        case GL_UNSIGNED_BYTE:
          *out++ = static_cast<uint16_t>(index ? u : u * 257);
          break;
        case GL_BYTE: {
          const int s = static_cast<int8_t>(u);
          *out++ = static_cast<uint16_t>(index ? s : s * 516);
          break;
        }
        case GL_UNSIGNED_SHORT:
          *out++ = static_cast<uint16_t>(u);
          break;
        case GL_SHORT: {
          const int s = static_cast<int16_t>(u);
          *out++ = static_cast<uint16_t>(index ? s : s * 2);
          break;
        }
        case GL_UNSIGNED_INT:
          *out++ = static_cast<uint16_t>(index ? u : u >> 16);
          break;
        case GL_INT: {
          const auto s = static_cast<int32_t>(u);
          *out++ = static_cast<uint16_t>(index ? s : s >> 15);
          break;
        }
        default: {  // GL_FLOAT
          float f;
          std::memcpy(&f, &u, 4);
          *out++ = toUshort(double{index ? f : 65535.0f * f});
          break;
        }
      }
    }
  }
}

void packImage(const PixelStoreModes& m, GLint w, GLint h, GLenum format, GLenum type,
               const uint16_t* in, void* data) {
  const int comps = componentsOf(format);
  const bool index = isIndexFormat(format);
  auto* base = static_cast<uint8_t*>(data);
  const std::size_t perRow = static_cast<std::size_t>(w) * static_cast<std::size_t>(comps);
  if (type == GL_BITMAP) {
    const std::size_t row = bitmapRowBytes(m, w, comps);
    const std::size_t skipBits = static_cast<std::size_t>(m.skipPixels) * std::size_t(comps);
    for (GLint y = 0; y < h; ++y) {
      uint8_t* p = base + static_cast<std::size_t>(m.skipRows + y) * row + skipBits / 8;
      std::size_t bit = skipBits % 8;
      for (std::size_t e = 0; e < perRow; ++e, ++in) {
        const bool on = index ? (*in & 1) != 0 : *in > 32767;
        const auto mask = static_cast<uint8_t>(1u << (m.lsbFirst ? bit : 7 - bit));
        *p = static_cast<uint8_t>(on ? *p | mask : *p & ~mask);
        if (++bit == 8) bit = 0, ++p;
      }
    }
    return;
  }
  const PackedLayout packed = packedLayout(type);
  const int elem = elementBytes(type);
  const bool swap = m.swapBytes && elem > 1;
  const std::size_t groupBytes = static_cast<std::size_t>(packed.bytes ? elem : elem * comps);
  const std::size_t row = rowBytes(m, w, groupBytes);
  const std::size_t elems = packed.bytes ? static_cast<std::size_t>(w) : perRow;
  for (GLint y = 0; y < h; ++y) {
    uint8_t* p = base + static_cast<std::size_t>(m.skipRows + y) * row +
                 static_cast<std::size_t>(m.skipPixels) * groupBytes;
    for (std::size_t e = 0; e < elems; ++e, p += elem) {
      uint32_t u = 0;
      if (packed.bytes) {
        for (int k = 0; k < packed.count; ++k) {
          const auto [shift, bits] = packed.field[std::size_t(k)];
          const uint32_t max = (1u << bits) - 1;
          const auto c = static_cast<float>(*in++ / 65535.0);
          const uint32_t v = shoveComponent(type, c, max);
          u |= (v << shift) & (max << shift);
        }
        storeUnsigned(p, elem, swap, u);
        continue;
      }
      const uint16_t c = *in++;
      switch (type) {
        case GL_UNSIGNED_BYTE:
          u = index ? c & 0xFFu : uint32_t{c} >> 8;
          break;
        case GL_BYTE:
          u = index ? c & 0xFFu : uint32_t{c} >> 9;
          break;
        case GL_UNSIGNED_SHORT:
          u = c;
          break;
        case GL_SHORT:
          u = index ? c : uint32_t{c} >> 1;
          break;
        case GL_UNSIGNED_INT:
          u = index ? c : uint32_t{c} * 65537u;
          break;
        case GL_INT:
          u = index ? c : (uint32_t{c} * 65537u) / 2;
          break;
        default: {  // GL_FLOAT
          const float f = index ? float(c) : float(c) / 65535.0f;
          std::memcpy(&u, &f, 4);
          break;
        }
      }
      storeUnsigned(p, elem, swap, u);
    }
  }
}

namespace {

std::size_t groupBytesOf(GLenum format, GLenum type) {
  const int elem = elementBytes(type);
  return static_cast<std::size_t>(isPackedType(type) ? elem : elem * componentsOf(format));
}

}  // namespace

std::size_t imageStride(const PixelStoreModes& m, GLint w, GLint h, GLenum format, GLenum type) {
  return static_cast<std::size_t>(m.imageHeight > 0 ? m.imageHeight : h) *
         rowBytes(m, w, groupBytesOf(format, type));
}

std::size_t imageExtent(const PixelStoreModes& m, GLint w, GLint h, GLint d, GLenum format,
                        GLenum type) {
  const std::size_t group = groupBytesOf(format, type);
  return imageStride(m, w, h, format, type) * std::size_t(m.skipImages + d - 1) +
         rowBytes(m, w, group) * std::size_t(m.skipRows + h - 1) +
         group * std::size_t(m.skipPixels + w);
}

void unpackImage3D(const PixelStoreModes& m, GLint w, GLint h, GLint d, GLenum format, GLenum type,
                   const void* data, uint16_t* out) {
  const std::size_t stride = imageStride(m, w, h, format, type);
  const std::size_t perImage = std::size_t(w) * std::size_t(h) * std::size_t(componentsOf(format));
  for (GLint z = 0; z < d; ++z)
    unpackImage(m, w, h, format, type,
                static_cast<const uint8_t*>(data) + std::size_t(m.skipImages + z) * stride,
                out + std::size_t(z) * perImage);
}

void packImage3D(const PixelStoreModes& m, GLint w, GLint h, GLint d, GLenum format, GLenum type,
                 const uint16_t* in, void* data) {
  const std::size_t stride = imageStride(m, w, h, format, type);
  const std::size_t perImage = std::size_t(w) * std::size_t(h) * std::size_t(componentsOf(format));
  for (GLint z = 0; z < d; ++z)
    packImage(m, w, h, format, type, in + std::size_t(z) * perImage,
              static_cast<uint8_t*>(data) + std::size_t(m.skipImages + z) * stride);
}

}  // namespace softgl::glu
