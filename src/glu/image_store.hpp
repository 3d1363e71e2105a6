#pragma once
// Client images as GLU's mipmap code sees them: read with the GL unpack
// pixel-store modes into 16-bit components, written back with the pack modes
// (libGLU works at 16 bits per component between its input and output).
#include <GL/gl.h>

#include <cstdint>
#include <vector>

namespace softgl::glu {

struct PixelStoreModes {
  GLint alignment = 4, rowLength = 0, skipRows = 0, skipPixels = 0;
  GLint imageHeight = 0, skipImages = 0;
  bool swapBytes = false, lsbFirst = false;
};

PixelStoreModes currentUnpackModes();  // glGetIntegerv(GL_UNPACK_*)
PixelStoreModes currentPackModes();    // glGetIntegerv(GL_PACK_*)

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

// Box filter from win x hin to wout x hout (halving exactly when the sizes
// are half), components interleaved.
void scaleImage(int components, GLint win, GLint hin, const uint16_t* in, GLint wout, GLint hout,
                uint16_t* out);

}  // namespace softgl::glu
