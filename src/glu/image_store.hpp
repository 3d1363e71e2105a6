#pragma once
// Client images as GLU's mipmap code sees them: read with the GL unpack
// pixel-store modes into 16-bit components, written back with the pack modes
// (libGLU works at 16 bits per component between its input and output).
#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <vector>

namespace softgl::glu {

struct PixelStoreModes {
  GLint alignment = 4, rowLength = 0, skipRows = 0, skipPixels = 0;
  GLint imageHeight = 0, skipImages = 0;
  bool swapBytes = false, lsbFirst = false;
};

// `bytes` rounded up to a multiple of the alignment (a row's padding).
std::size_t alignRow(std::size_t bytes, GLint alignment);

PixelStoreModes currentUnpackModes();  // glGetIntegerv(GL_UNPACK_*)
PixelStoreModes currentPackModes();    // glGetIntegerv(GL_PACK_*)

// One packed pixel type: container bytes and the (shift, bits) of each
// component in format order; bytes == 0 for the other types.
struct PackedLayout {
  int bytes = 0;
  int count = 0;
  std::array<std::array<int, 2>, 4> field{};
};
PackedLayout packedLayout(GLenum type);
int elementBytes(GLenum type);  // bytes of one element (one packed pixel); 0 if unknown
// An element of `bytes` bytes as an unsigned value, bytes reversed when swap.
uint32_t loadUnsigned(const uint8_t* p, int bytes, bool swap);
void storeUnsigned(uint8_t* p, int bytes, bool swap, uint32_t v);

// A normalised component c back to `max` levels, rounded as libGLU's shove
// routines do it (the 5_6_5_REV and 2_3_3_REV ones multiply in double).
uint32_t shoveComponent(GLenum type, float c, uint32_t max);

bool legalFormat(GLenum format);
bool legalType(GLenum type);
bool isPackedType(GLenum type);
// A packed type only goes with the formats whose component count it has.
bool legalFormatForType(GLenum format, GLenum type);
bool isIndexFormat(GLenum format);  // COLOR_INDEX, STENCIL_INDEX: no scaling
int componentsOf(GLenum format);    // components of a pixel group

// w x h (x d) pixels of format/type at `data` -> components in `out`.
void unpackImage(const PixelStoreModes& m, GLint w, GLint h, GLenum format, GLenum type,
                 const void* data, uint16_t* out);
void packImage(const PixelStoreModes& m, GLint w, GLint h, GLenum format, GLenum type,
               const uint16_t* in, void* data);
// The same for w x h x d images (imageHeight and skipImages apply; no GL_BITMAP).
void unpackImage3D(const PixelStoreModes& m, GLint w, GLint h, GLint d, GLenum format, GLenum type,
                   const void* data, uint16_t* out);
void packImage3D(const PixelStoreModes& m, GLint w, GLint h, GLint d, GLenum format, GLenum type,
                 const uint16_t* in, void* data);
// Bytes from one image to the next: rows per image x padded row bytes.
std::size_t imageStride(const PixelStoreModes& m, GLint w, GLint h, GLenum format, GLenum type);
// The bytes from `data` that (un)packImage3D touches, skips included.
std::size_t imageExtent(const PixelStoreModes& m, GLint w, GLint h, GLint d, GLenum format,
                        GLenum type);

// Box filter from win x hin to wout x hout (halving exactly when the sizes
// are half), components interleaved.
void scaleImage(int components, GLint win, GLint hin, const uint16_t* in, GLint wout, GLint hout,
                uint16_t* out);
// The same box filter in 3D (libGLU's scaleInternal3D), which never takes
// the halving shortcut.
void scaleImage3D(int components, GLint win, GLint hin, GLint din, const uint16_t* in, GLint wout,
                  GLint hout, GLint dout, uint16_t* out);

}  // namespace softgl::glu
