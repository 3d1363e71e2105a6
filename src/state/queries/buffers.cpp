// Buffer object bindings (GL 1.5 table 6.7 and 6.8's *_BUFFER_BINDING).
#include "state/queries/value.hpp"

namespace softgl::state {

QueryResult queryBuffers(Context& ctx, GLenum pname) {
  const ArrayState& a = ctx.arrays;
  switch (pname) {
    case GL_ARRAY_BUFFER_BINDING:
      return integer(ctx.buffers.arrayBuffer);
    case GL_ELEMENT_ARRAY_BUFFER_BINDING:
      return integer(ctx.buffers.elementArrayBuffer);
    case GL_VERTEX_ARRAY_BUFFER_BINDING:
      return integer(a.vertex.buffer);
    case GL_NORMAL_ARRAY_BUFFER_BINDING:
      return integer(a.normal.buffer);
    case GL_COLOR_ARRAY_BUFFER_BINDING:
      return integer(a.color.buffer);
    case GL_INDEX_ARRAY_BUFFER_BINDING:
      return integer(a.index.buffer);
    case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING:
      return integer(a.edgeFlag.buffer);
    case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING:
      return integer(a.secondaryColor.buffer);
    case GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING:
      return integer(a.fogCoord.buffer);
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING:  // of the client active unit
      return integer(a.texcoord[static_cast<size_t>(a.clientActiveTexture - GL_TEXTURE0)].buffer);
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
