// glSampleCoverage (GL 1.3; ARB_multisample's name too) and the compressed
// texture entry points (GL 1.3, ARB_texture_compression's names are not
// exported: no compressed format is offered, so the extension is not
// advertised).
#define GL_GLEXT_PROTOTYPES 1
#include "api/dispatch.hpp"
#include "state/texture/compressed.hpp"
#include "state/fragment/multisample.hpp"

using namespace softgl;

extern "C" {

GLAPI void APIENTRY glSampleCoverage(GLfloat value, GLboolean invert) {
  api::listed<state::sampleCoverage>(value, invert);
}
GLAPI void APIENTRY glSampleCoverageARB(GLfloat value, GLboolean invert) {
  api::listed<state::sampleCoverage>(value, invert);
}

// The image commands are compiled (their error is raised when the list
// runs); the data is never read, so no copy is needed.
GLAPI void APIENTRY glCompressedTexImage1D(GLenum, GLint, GLenum, GLsizei, GLint, GLsizei,
                                           const void*) {
  api::listed<state::rejectCompressedImage>();
}
GLAPI void APIENTRY glCompressedTexImage2D(GLenum, GLint, GLenum, GLsizei, GLsizei, GLint, GLsizei,
                                           const void*) {
  api::listed<state::rejectCompressedImage>();
}
GLAPI void APIENTRY glCompressedTexImage3D(GLenum, GLint, GLenum, GLsizei, GLsizei, GLsizei, GLint,
                                           GLsizei, const void*) {
  api::listed<state::rejectCompressedImage>();
}
GLAPI void APIENTRY glCompressedTexSubImage1D(GLenum target, GLint, GLint, GLsizei, GLenum, GLsizei,
                                              const void*) {
  api::listed<state::rejectCompressedSubImage>(1, target);
}
GLAPI void APIENTRY glCompressedTexSubImage2D(GLenum target, GLint, GLint, GLint, GLsizei, GLsizei,
                                              GLenum, GLsizei, const void*) {
  api::listed<state::rejectCompressedSubImage>(2, target);
}
GLAPI void APIENTRY glCompressedTexSubImage3D(GLenum target, GLint, GLint, GLint, GLint, GLsizei,
                                              GLsizei, GLsizei, GLenum, GLsizei, const void*) {
  api::listed<state::rejectCompressedSubImage>(3, target);
}
GLAPI void APIENTRY glGetCompressedTexImage(GLenum target, GLint level, void* img) {
  api::immediate<state::getCompressedTexImage>(target, level, img);
}

}  // extern "C"
