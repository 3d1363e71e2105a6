// Texture objects and bindings (GL 1.5 §3.8.12): names, binding per unit and
// target, deletion (which rebinds the defaults), priorities and residency.
#include <algorithm>

#include <GL/glext.h>

#include "state/core/gl_checks.hpp"
#include "state/texture/commands.hpp"

namespace softgl::state {

namespace {

std::shared_ptr<TextureObject> newObject(GLuint name, int target) {
  auto obj = std::make_shared<TextureObject>();
  obj->name = name;
  obj->target = target;
  return obj;
}

// The named object, or null for 0 and names that are not textures.
std::shared_ptr<TextureObject> namedObject(Context& ctx, GLuint name) {
  if (name == 0) return nullptr;
  TextureNamespace& ns = *ctx.texture.objects.names;
  const std::lock_guard<std::mutex> lock(ns.mutex);
  const auto it = ns.named.find(name);
  return it == ns.named.end() ? nullptr : it->second;
}

}  // namespace

TextureObjectState::TextureObjectState() {
  for (int t = 0; t < kTexTargetCount; ++t) {
    defaults[static_cast<size_t>(t)] = newObject(0, t);
    proxies[static_cast<size_t>(t)].target = t;
    for (TextureUnitBinding& u : units)
      u.bound[static_cast<size_t>(t)] = defaults[static_cast<size_t>(t)];
  }
}

int targetIndexOf(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D:
      return kTex1D;
    case GL_TEXTURE_2D:
      return kTex2D;
    case GL_TEXTURE_3D:
      return kTex3D;
    case GL_TEXTURE_CUBE_MAP:
      return kTexCube;
    default:
      return -1;
  }
}

TextureObject& boundTexture(Context& ctx, int t) {
  return *ctx.texture.objects.units[static_cast<size_t>(ctx.transform.activeTexture)]
              .bound[static_cast<size_t>(t)];
}

void genTextures(Context& ctx, GLsizei n, GLuint* names) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (n < 0) return ctx.setError(GL_INVALID_VALUE);
  if (n == 0 || names == nullptr) return;
  TextureNamespace& ns = *ctx.texture.objects.names;
  const std::lock_guard<std::mutex> lock(ns.mutex);
  auto& named = ns.named;
  // Unused names in increasing order, from one past the largest name in use.
  GLuint next = named.empty() ? 1 : named.rbegin()->first + 1;
  for (GLsizei i = 0; i < n; ++i) {
    while (next == 0 || named.count(next)) ++next;
    named.emplace(next, nullptr);
    names[i] = next++;
  }
}

void deleteTextures(Context& ctx, GLsizei n, const GLuint* names) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (n < 0) return ctx.setError(GL_INVALID_VALUE);
  if (names == nullptr) return;
  TextureObjectState& s = ctx.texture.objects;
  const std::lock_guard<std::mutex> lock(s.names->mutex);
  for (GLsizei i = 0; i < n; ++i) {
    if (names[i] == 0) continue;
    auto& named = s.names->named;
    const auto it = named.find(names[i]);
    if (it == named.end()) continue;
    // A deleted texture that is bound reverts to the default of its target
    // on every unit (§3.8.12).
    if (it->second) {
      for (TextureUnitBinding& u : s.units)
        for (int t = 0; t < kTexTargetCount; ++t)
          if (u.bound[static_cast<size_t>(t)] == it->second)
            u.bound[static_cast<size_t>(t)] = s.defaults[static_cast<size_t>(t)];
    }
    named.erase(it);
  }
  ctx.dirty |= kDirtyTexture;
}

void bindTexture(Context& ctx, GLenum target, GLuint name) {
  if (rejectInsideBeginEnd(ctx)) return;
  const int t = targetIndexOf(target);
  if (t < 0) return ctx.setError(GL_INVALID_ENUM);
  TextureObjectState& s = ctx.texture.objects;
  std::shared_ptr<TextureObject> obj;
  if (name == 0) {
    obj = s.defaults[static_cast<size_t>(t)];
  } else {
    const std::lock_guard<std::mutex> lock(s.names->mutex);
    std::shared_ptr<TextureObject>& slot = s.names->named[name];
    if (!slot) slot = newObject(name, t);
    // A name keeps the target it was first bound to.
    if (slot->target != t) return ctx.setError(GL_INVALID_OPERATION);
    obj = slot;
  }
  auto& bound =
      s.units[static_cast<size_t>(ctx.transform.activeTexture)].bound[static_cast<size_t>(t)];
  // Rebinding a shared object picks up what other contexts did to it.
  if (bound == obj && !s.shared()) return;
  bound = std::move(obj);
  ctx.dirty |= kDirtyTexture;
}

GLboolean isTexture(Context& ctx, GLuint name) {
  if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
  return namedObject(ctx, name) != nullptr ? GL_TRUE : GL_FALSE;
}

void prioritizeTextures(Context& ctx, GLsizei n, const GLuint* names, const GLfloat* priorities) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (n < 0) return ctx.setError(GL_INVALID_VALUE);
  if (names == nullptr || priorities == nullptr) return;
  for (GLsizei i = 0; i < n; ++i) {
    // Names that are not textures (and 0) are ignored silently.
    if (const std::shared_ptr<TextureObject> obj = namedObject(ctx, names[i])) {
      const float p = priorities[i];
      obj->params.priority = p == p ? std::clamp(p, 0.0f, 1.0f) : 0.0f;
    }
  }
}

// Every texture is resident: softgl has no texture memory apart from the store.
GLboolean areTexturesResident(Context& ctx, GLsizei n, const GLuint* names, GLboolean*) {
  if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
  if (n < 0) {
    ctx.setError(GL_INVALID_VALUE);
    return GL_FALSE;
  }
  if (names == nullptr) return GL_TRUE;
  for (GLsizei i = 0; i < n; ++i) {
    if (namedObject(ctx, names[i]) == nullptr) {
      ctx.setError(GL_INVALID_VALUE);
      return GL_FALSE;
    }
  }
  // All resident: GL leaves `residences` untouched in that case.
  return GL_TRUE;
}

}  // namespace softgl::state
