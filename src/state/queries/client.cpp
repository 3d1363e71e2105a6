// Client and list state (GL 1.5 tables 6.6-6.8, 6.19 pixel store, 6.29
// lists).
#include "state/pixels/store.hpp"
#include "state/queries/value.hpp"

namespace softgl::state {

namespace {
const ArrayPointer& clientTexCoords(const Context& ctx) {
  return ctx.arrays.texcoord[static_cast<size_t>(ctx.arrays.clientActiveTexture - GL_TEXTURE0)];
}
}  // namespace

QueryResult queryClient(Context& ctx, GLenum pname) {
  const ArrayState& a = ctx.arrays;
  const ArrayPointer& tex = clientTexCoords(ctx);
  switch (pname) {
    case GL_CLIENT_ACTIVE_TEXTURE:
      return integer(a.clientActiveTexture);
    case GL_VERTEX_ARRAY:
      return boolean(a.vertex.enabled);
    case GL_VERTEX_ARRAY_SIZE:
      return integer(a.vertex.size);
    case GL_VERTEX_ARRAY_TYPE:
      return integer(a.vertex.type);
    case GL_VERTEX_ARRAY_STRIDE:
      return integer(a.vertex.stride);
    case GL_NORMAL_ARRAY:
      return boolean(a.normal.enabled);
    case GL_NORMAL_ARRAY_TYPE:
      return integer(a.normal.type);
    case GL_NORMAL_ARRAY_STRIDE:
      return integer(a.normal.stride);
    case GL_COLOR_ARRAY:
      return boolean(a.color.enabled);
    case GL_COLOR_ARRAY_SIZE:
      return integer(a.color.size);
    case GL_COLOR_ARRAY_TYPE:
      return integer(a.color.type);
    case GL_COLOR_ARRAY_STRIDE:
      return integer(a.color.stride);
    case GL_SECONDARY_COLOR_ARRAY:
      return boolean(a.secondaryColor.enabled);
    case GL_SECONDARY_COLOR_ARRAY_SIZE:
      return integer(a.secondaryColor.size);
    case GL_SECONDARY_COLOR_ARRAY_TYPE:
      return integer(a.secondaryColor.type);
    case GL_SECONDARY_COLOR_ARRAY_STRIDE:
      return integer(a.secondaryColor.stride);
    case GL_FOG_COORDINATE_ARRAY:
      return boolean(a.fogCoord.enabled);
    case GL_FOG_COORDINATE_ARRAY_TYPE:
      return integer(a.fogCoord.type);
    case GL_FOG_COORDINATE_ARRAY_STRIDE:
      return integer(a.fogCoord.stride);
    case GL_INDEX_ARRAY:
      return boolean(a.index.enabled);
    case GL_INDEX_ARRAY_TYPE:
      return integer(a.index.type);
    case GL_INDEX_ARRAY_STRIDE:
      return integer(a.index.stride);
    case GL_TEXTURE_COORD_ARRAY:
      return boolean(tex.enabled);
    case GL_TEXTURE_COORD_ARRAY_SIZE:
      return integer(tex.size);
    case GL_TEXTURE_COORD_ARRAY_TYPE:
      return integer(tex.type);
    case GL_TEXTURE_COORD_ARRAY_STRIDE:
      return integer(tex.stride);
    case GL_EDGE_FLAG_ARRAY:
      return boolean(a.edgeFlag.enabled);
    case GL_EDGE_FLAG_ARRAY_STRIDE:
      return integer(a.edgeFlag.stride);

    // GL_LIST_MODE and GL_LIST_INDEX are 0 while no list is compiled.
    case GL_LIST_BASE:
      return integer(ctx.lists.base);
    case GL_LIST_INDEX:
      return integer(ctx.lists.compiling ? ctx.lists.compilingName : 0);
    case GL_LIST_MODE:
      return integer(ctx.lists.compiling ? ctx.lists.compileMode : 0);
    default:
      break;
  }
  if (const std::optional<GLint> ps = pixelStoreValue(ctx, pname)) {
    const bool isFlag = pname == GL_PACK_SWAP_BYTES || pname == GL_PACK_LSB_FIRST ||
                        pname == GL_UNPACK_SWAP_BYTES || pname == GL_UNPACK_LSB_FIRST;
    return isFlag ? boolean(*ps != 0) : integer(*ps);
  }
  return std::nullopt;
}

}  // namespace softgl::state
