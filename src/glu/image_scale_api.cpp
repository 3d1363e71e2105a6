// gluScaleImage (GLU 1.3 §3.1): unpack with the GL unpack modes, box-filter
// at 16 bits per component, pack with the GL pack modes. Error codes and
// their order are libGLU's.
#include <GL/glu.h>

#include <new>
#include <vector>

#include "glu/image_store.hpp"

using namespace softgl::glu;

extern "C" {

GLAPI GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn,
                                     const void* dataIn, GLsizei wOut, GLsizei hOut, GLenum typeOut,
                                     GLvoid* dataOut) {
  if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0) return 0;
  if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0) return GLU_INVALID_VALUE;
  if (!legalFormat(format) || !legalType(typeIn) || !legalType(typeOut)) return GLU_INVALID_ENUM;
  if (!legalFormatForType(format, typeIn) || !legalFormatForType(format, typeOut))
    return GLU_INVALID_OPERATION;
  const auto comps = static_cast<std::size_t>(componentsOf(format));
  std::vector<uint16_t> before, after;
  try {
    before.resize(static_cast<std::size_t>(wIn) * static_cast<std::size_t>(hIn) * comps);
    after.resize(static_cast<std::size_t>(wOut) * static_cast<std::size_t>(hOut) * comps);
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  }
  unpackImage(currentUnpackModes(), wIn, hIn, format, typeIn, dataIn, before.data());
  scaleImage(static_cast<int>(comps), wIn, hIn, before.data(), wOut, hOut, after.data());
  packImage(currentPackModes(), wOut, hOut, format, typeOut, after.data(), dataOut);
  return 0;
}

}  // extern "C"
