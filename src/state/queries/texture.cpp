// glGet of the texture object state and limits (GL 1.5 tables 6.18, 6.26-6.28).
#include <GL/glext.h>

#include "state/queries/value.hpp"
#include "state/texture/commands.hpp"

namespace softgl::state {

QueryResult queryTexture(Context& ctx, GLenum pname) {
  const TextureUnitBinding& u =
      ctx.texture.objects.units[static_cast<size_t>(ctx.transform.activeTexture)];
  switch (pname) {
    case GL_TEXTURE_BINDING_1D:
      return integer(u.bound[kTex1D]->name);
    case GL_TEXTURE_BINDING_2D:
      return integer(u.bound[kTex2D]->name);
    case GL_TEXTURE_BINDING_3D:
      return integer(u.bound[kTex3D]->name);
    case GL_TEXTURE_BINDING_CUBE_MAP:
      return integer(u.bound[kTexCube]->name);
    case GL_MAX_TEXTURE_SIZE:
      return integer(kMaxTextureSize);
    case GL_MAX_3D_TEXTURE_SIZE:
      return integer(kMax3DTextureSize);
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE:
      return integer(kMaxCubeMapTextureSize);
    case GL_MAX_TEXTURE_LOD_BIAS:
      return real(kMaxTextureLodBias);
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
