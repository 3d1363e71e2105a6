// Multisample state (GL 1.5 table 6.13 and 6.26's SAMPLE_BUFFERS/SAMPLES)
// and the compressed texture formats (table 6.25: none offered).
#include "state/queries/value.hpp"

namespace softgl::state {

QueryResult queryMultisample(Context& ctx, GLenum pname) {
  switch (pname) {
    case GL_SAMPLE_COVERAGE_VALUE:
      return real(ctx.multisample.coverageValue);
    case GL_SAMPLE_COVERAGE_INVERT:
      return boolean(ctx.multisample.coverageInvert);
    case GL_SAMPLE_BUFFERS:  // single-sample framebuffers only
    case GL_SAMPLES:
      return integer(0);
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS:
      return integer(0);
    case GL_COMPRESSED_TEXTURE_FORMATS:
      return makeValue(QueryKind::Integer, {});  // an empty list: nothing is written
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
