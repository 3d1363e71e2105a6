#include "state/transform/lighting.hpp"

#include "state/core/gl_checks.hpp"
#include "state/core/int_conversion.hpp"

namespace softgl::state {

namespace {

bool isColorParam(GLenum pname) {
  return pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR ||
         pname == GL_EMISSION || pname == GL_AMBIENT_AND_DIFFUSE || pname == GL_LIGHT_MODEL_AMBIENT;
}

// Integer forms: colours map linearly (table 2.6), everything else converts directly.
Params4f toFloat(GLenum pname, const Params4i& p) {
  Params4f f{};
  for (size_t i = 0; i < 4; ++i)
    f[i] = isColorParam(pname) ? normalizeInt(p[i]) : static_cast<float>(p[i]);
  return f;
}

glm::vec4 vec4Of(const Params4f& p) {
  return {p[0], p[1], p[2], p[3]};
}

// Faces a face enum selects in LightingState::material; false if invalid.
bool faceRange(GLenum face, int& first, int& last) {
  switch (face) {
    case GL_FRONT:
      first = last = 0;
      return true;
    case GL_BACK:
      first = last = 1;
      return true;
    case GL_FRONT_AND_BACK:
      first = 0, last = 1;
      return true;
    default:
      return false;
  }
}

void setLight(Context& ctx, GLenum light, GLenum pname, const Params4f& p) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + static_cast<GLenum>(kMaxLights)) {
    ctx.setError(GL_INVALID_ENUM);
    return;
  }
  Light& l = ctx.lighting.lights[light - GL_LIGHT0];
  const glm::dmat4& mv = ctx.transform.modelview.top();
  switch (pname) {
    case GL_AMBIENT:
      l.ambient = vec4Of(p);
      break;
    case GL_DIFFUSE:
      l.diffuse = vec4Of(p);
      break;
    case GL_SPECULAR:
      l.specular = vec4Of(p);
      break;
    case GL_POSITION:
      l.positionEye = glm::vec4(mv * glm::dvec4(p[0], p[1], p[2], p[3]));
      break;
    case GL_SPOT_DIRECTION:  // by the upper 3x3 of the modelview, not its inverse
      l.spotDirectionEye = glm::vec3(glm::dmat3(mv) * glm::dvec3(p[0], p[1], p[2]));
      break;
    case GL_SPOT_EXPONENT:
      if (!(p[0] >= 0.0f && p[0] <= 128.0f)) return ctx.setError(GL_INVALID_VALUE);
      l.spotExponent = p[0];
      break;
    case GL_SPOT_CUTOFF:
      if (!((p[0] >= 0.0f && p[0] <= 90.0f) || p[0] == 180.0f))
        return ctx.setError(GL_INVALID_VALUE);
      l.spotCutoff = p[0];
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (!(p[0] >= 0.0f)) return ctx.setError(GL_INVALID_VALUE);
      (pname == GL_CONSTANT_ATTENUATION ? l.constantAttenuation
       : pname == GL_LINEAR_ATTENUATION ? l.linearAttenuation
                                        : l.quadraticAttenuation) = p[0];
      break;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  ctx.dirty |= kDirtyLighting;
}

void setLightModel(Context& ctx, GLenum pname, const Params4f& p) {
  if (rejectInsideBeginEnd(ctx)) return;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      ctx.lighting.modelAmbient = vec4Of(p);
      break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      ctx.lighting.localViewer = p[0] != 0.0f;
      break;
    case GL_LIGHT_MODEL_TWO_SIDE:
      ctx.lighting.twoSide = p[0] != 0.0f;
      break;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      const auto v = static_cast<GLenum>(p[0]);
      if (p[0] != static_cast<float>(v) ||
          (v != GL_SINGLE_COLOR && v != GL_SEPARATE_SPECULAR_COLOR))
        return ctx.setError(GL_INVALID_ENUM);
      ctx.lighting.colorControl = v;
      break;
    }
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  ctx.dirty |= kDirtyLighting;
}

// glMaterial between Begin and End: the vertices so far keep the material in
// effect before the change. batch.materials[k] holds each snapshot;
// materialIndex[i] picks one per vertex (0 is never used by a vertex, so it
// does not matter whether a reader takes index 0 as "the plan's own").
void snapshotBatchMaterialBefore(Context& ctx) {
  pipeline::VertexBatch& b = ctx.batch;
  if (!b.materials.empty()) return;
  b.materials.assign(2, ctx.lighting.material);
  b.materialIndex.assign(b.size(), 1);
}

void snapshotBatchMaterialAfter(Context& ctx) {
  ctx.batch.materials.push_back(ctx.lighting.material);
}

void setMaterial(Context& ctx, GLenum face, GLenum pname, const Params4f& p) {
  int first = 0, last = 0;
  if (!faceRange(face, first, last)) return ctx.setError(GL_INVALID_ENUM);
  if (materialParamCount(pname) == 0) return ctx.setError(GL_INVALID_ENUM);
  if (pname == GL_SHININESS && !(p[0] >= 0.0f && p[0] <= 128.0f))
    return ctx.setError(GL_INVALID_VALUE);
  if (ctx.insideBeginEnd) snapshotBatchMaterialBefore(ctx);
  for (int f = first; f <= last; ++f) {
    pipeline::Material& m = ctx.lighting.material[static_cast<size_t>(f)];
    switch (pname) {
      case GL_AMBIENT:
        m.ambient = vec4Of(p);
        break;
      case GL_DIFFUSE:
        m.diffuse = vec4Of(p);
        break;
      case GL_AMBIENT_AND_DIFFUSE:
        m.ambient = m.diffuse = vec4Of(p);
        break;
      case GL_SPECULAR:
        m.specular = vec4Of(p);
        break;
      case GL_EMISSION:
        m.emission = vec4Of(p);
        break;
      case GL_SHININESS:
        m.shininess = p[0];
        break;
      default:  // GL_COLOR_INDEXES
        ctx.lighting.colorIndexes[static_cast<size_t>(f)] = {p[0], p[1], p[2]};
        break;
    }
  }
  if (ctx.insideBeginEnd) snapshotBatchMaterialAfter(ctx);
  ctx.dirty |= kDirtyLighting;
}

}  // namespace

int lightParamCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
      return 4;
    case GL_SPOT_DIRECTION:
      return 3;
    case GL_SPOT_EXPONENT:
    case GL_SPOT_CUTOFF:
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      return 1;
    default:
      return 0;
  }
}

int lightModelParamCount(GLenum pname) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
    case GL_LIGHT_MODEL_TWO_SIDE:
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      return 1;
    default:
      return 0;
  }
}

int materialParamCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
      return 4;
    case GL_COLOR_INDEXES:
      return 3;
    case GL_SHININESS:
      return 1;
    default:
      return 0;
  }
}

// The scalar forms accept only single-valued pnames (GL 1.5 §2.14.2).
void lightf(Context& ctx, GLenum light, GLenum pname, float param) {
  if (lightParamCount(pname) != 1 && !ctx.insideBeginEnd) return ctx.setError(GL_INVALID_ENUM);
  setLight(ctx, light, pname, {param, 0, 0, 0});
}
void lighti(Context& ctx, GLenum light, GLenum pname, GLint param) {
  lightf(ctx, light, pname, static_cast<float>(param));
}
void lightfv(Context& ctx, GLenum light, GLenum pname, const Params4f& params) {
  setLight(ctx, light, pname, params);
}
void lightiv(Context& ctx, GLenum light, GLenum pname, const Params4i& params) {
  setLight(ctx, light, pname, toFloat(pname, params));
}

void lightModelf(Context& ctx, GLenum pname, float param) {
  if (lightModelParamCount(pname) != 1 && !ctx.insideBeginEnd) return ctx.setError(GL_INVALID_ENUM);
  setLightModel(ctx, pname, {param, 0, 0, 0});
}
void lightModeli(Context& ctx, GLenum pname, GLint param) {
  lightModelf(ctx, pname, static_cast<float>(param));
}
void lightModelfv(Context& ctx, GLenum pname, const Params4f& params) {
  setLightModel(ctx, pname, params);
}
void lightModeliv(Context& ctx, GLenum pname, const Params4i& params) {
  setLightModel(ctx, pname, toFloat(pname, params));
}

void materialf(Context& ctx, GLenum face, GLenum pname, float param) {
  if (pname != GL_SHININESS) return ctx.setError(GL_INVALID_ENUM);
  setMaterial(ctx, face, pname, {param, 0, 0, 0});
}
void materiali(Context& ctx, GLenum face, GLenum pname, GLint param) {
  materialf(ctx, face, pname, static_cast<float>(param));
}
void materialfv(Context& ctx, GLenum face, GLenum pname, const Params4f& params) {
  setMaterial(ctx, face, pname, params);
}
void materialiv(Context& ctx, GLenum face, GLenum pname, const Params4i& params) {
  setMaterial(ctx, face, pname, toFloat(pname, params));
}

void applyColorMaterial(Context& ctx) {
  LightingState& ls = ctx.lighting;
  if (!ls.colorMaterialEnabled) return;
  int first = 0, last = 1;
  faceRange(ls.colorMaterialFace, first, last);
  const glm::vec4 c = ctx.current.color;
  // Only a change revalidates lighting: a glColor per vertex or per batch
  // with the same colour costs no new plan.
  bool changed = false;
  const auto set = [&c, &changed](glm::vec4& v) {
    changed = changed || v != c;
    v = c;
  };
  for (int f = first; f <= last; ++f) {
    pipeline::Material& m = ls.material[static_cast<size_t>(f)];
    switch (ls.colorMaterialMode) {
      case GL_AMBIENT:
        set(m.ambient);
        break;
      case GL_DIFFUSE:
        set(m.diffuse);
        break;
      case GL_SPECULAR:
        set(m.specular);
        break;
      case GL_EMISSION:
        set(m.emission);
        break;
      default:  // GL_AMBIENT_AND_DIFFUSE
        set(m.ambient);
        set(m.diffuse);
        break;
    }
  }
  if (changed) ctx.dirty |= kDirtyLighting;
}

void colorMaterial(Context& ctx, GLenum face, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  int first = 0, last = 0;
  if (!faceRange(face, first, last)) return ctx.setError(GL_INVALID_ENUM);
  if (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
      mode != GL_AMBIENT_AND_DIFFUSE)
    return ctx.setError(GL_INVALID_ENUM);
  ctx.lighting.colorMaterialFace = face;
  ctx.lighting.colorMaterialMode = mode;
  ctx.dirty |= kDirtyLighting;
  applyColorMaterial(ctx);
}

void shadeModel(Context& ctx, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (mode != GL_FLAT && mode != GL_SMOOTH) return ctx.setError(GL_INVALID_ENUM);
  ctx.lighting.shadeModel = mode;
  ctx.dirty |= kDirtyPrimitive;
}

}  // namespace softgl::state
