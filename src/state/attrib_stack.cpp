#include "state/attrib_stack.hpp"

#include "state/enables.hpp"
#include "state/gl_checks.hpp"

namespace softgl::state {

namespace {

// One entry per glPushAttrib group bit (GL 1.5 table 6.x "Attribute" column):
// what it saves and what it restores. This table is the one place to add
// state to a group. popAttrib marks every plan dirty: it is rare, and a
// missed dependency would be a silent bug.
struct AttribGroup {
  GLbitfield bit;
  void (*save)(const Context&, AttribFrame&);
  void (*restore)(Context&, const AttribFrame&);
};

constexpr AttribGroup kAttribGroups[] = {
    {GL_CURRENT_BIT, [](const Context& c, AttribFrame& f) { f.current = c.current; },
     [](Context& c, const AttribFrame& f) { c.current = f.current; }},
    {GL_POINT_BIT, [](const Context& c, AttribFrame& f) { f.point = c.point; },
     [](Context& c, const AttribFrame& f) { c.point = f.point; }},
    {GL_LINE_BIT, [](const Context& c, AttribFrame& f) { f.line = c.line; },
     [](Context& c, const AttribFrame& f) { c.line = f.line; }},
    {GL_POLYGON_BIT, [](const Context& c, AttribFrame& f) { f.polygon = c.polygon; },
     [](Context& c, const AttribFrame& f) {
       const std::array<uint8_t, 128> pattern = c.polygon.stipple;  // GL_POLYGON_STIPPLE_BIT's
       c.polygon = f.polygon;
       c.polygon.stipple = pattern;
     }},
    {GL_POLYGON_STIPPLE_BIT,
     [](const Context& c, AttribFrame& f) { f.polygonStipple = c.polygon.stipple; },
     [](Context& c, const AttribFrame& f) { c.polygon.stipple = f.polygonStipple; }},
    {GL_PIXEL_MODE_BIT,
     [](const Context& c, AttribFrame& f) { f.readBuffer = c.colorBuffer.readBuffer; },
     [](Context& c, const AttribFrame& f) { c.colorBuffer.readBuffer = f.readBuffer; }},
    {GL_LIGHTING_BIT, [](const Context& c, AttribFrame& f) { f.lighting = c.lighting; },
     [](Context& c, const AttribFrame& f) { c.lighting = f.lighting; }},
    {GL_FOG_BIT, [](const Context&, AttribFrame&) {}, [](Context&, const AttribFrame&) {}},
    {GL_DEPTH_BUFFER_BIT, [](const Context& c, AttribFrame& f) { f.depth = c.depth; },
     [](Context& c, const AttribFrame& f) { c.depth = f.depth; }},
    {GL_ACCUM_BUFFER_BIT, [](const Context& c, AttribFrame& f) { f.accum = c.accum; },
     [](Context& c, const AttribFrame& f) { c.accum = f.accum; }},
    {GL_STENCIL_BUFFER_BIT, [](const Context& c, AttribFrame& f) { f.stencil = c.stencil; },
     [](Context& c, const AttribFrame& f) { c.stencil = f.stencil; }},
    {GL_VIEWPORT_BIT, [](const Context& c, AttribFrame& f) { f.viewport = c.viewport; },
     [](Context& c, const AttribFrame& f) { c.viewport = f.viewport; }},
    {GL_TRANSFORM_BIT,
     [](const Context& c, AttribFrame& f) {
       const TransformState& t = c.transform;
       f.transform = {t.matrixMode, t.clipPlaneEye, t.clipPlaneEnabled, t.normalize,
                      t.rescaleNormal};
     },
     [](Context& c, const AttribFrame& f) {
       TransformState& t = c.transform;
       t.matrixMode = f.transform.matrixMode;
       t.clipPlaneEye = f.transform.clipPlaneEye;
       t.clipPlaneEnabled = f.transform.clipPlaneEnabled;
       t.normalize = f.transform.normalize;
       t.rescaleNormal = f.transform.rescaleNormal;
     }},
    {GL_ENABLE_BIT,
     [](const Context& c, AttribFrame& f) {
       // enableSlot only hands out the flag's address; nothing is written here.
       Context& mc = const_cast<Context&>(c);
       for (GLenum cap : enableCapabilities()) f.enables.push_back(*enableSlot(mc, cap)->flag);
       for (std::size_t u = 0; u < f.texGenEnabled.size(); ++u)
         f.texGenEnabled[u] = c.texture.env.gen[u].enabled;
     },
     [](Context& c, const AttribFrame& f) {
       std::size_t i = 0;
       for (GLenum cap : enableCapabilities()) *enableSlot(c, cap)->flag = f.enables[i++];
       for (std::size_t u = 0; u < f.texGenEnabled.size(); ++u)
         c.texture.env.gen[u].enabled = f.texGenEnabled[u];
     }},
    {GL_COLOR_BUFFER_BIT, [](const Context& c, AttribFrame& f) { f.colorBuffer = c.colorBuffer; },
     [](Context& c, const AttribFrame& f) {
       const GLenum readBuffer = c.colorBuffer.readBuffer;  // GL_PIXEL_MODE_BIT's
       c.colorBuffer = f.colorBuffer;
       c.colorBuffer.readBuffer = readBuffer;
     }},
    {GL_HINT_BIT, [](const Context& c, AttribFrame& f) { f.hints = c.hints; },
     [](Context& c, const AttribFrame& f) { c.hints = f.hints; }},
    {GL_EVAL_BIT, [](const Context& c, AttribFrame& f) { f.eval = c.evaluators.attribs; },
     [](Context& c, const AttribFrame& f) { c.evaluators.attribs = f.eval; }},
    {GL_LIST_BIT, [](const Context& c, AttribFrame& f) { f.listBase = c.lists.base; },
     [](Context& c, const AttribFrame& f) { c.lists.base = f.listBase; }},
    {GL_TEXTURE_BIT,
     [](const Context& c, AttribFrame& f) {
       f.activeTexture = c.transform.activeTexture;
       f.textureEnv = c.texture.env;
     },
     [](Context& c, const AttribFrame& f) {
       c.transform.activeTexture = f.activeTexture;
       c.texture.env = f.textureEnv;
     }},
    {GL_SCISSOR_BIT, [](const Context& c, AttribFrame& f) { f.scissor = c.scissor; },
     [](Context& c, const AttribFrame& f) { c.scissor = f.scissor; }},
    // GL_MULTISAMPLE_BIT: our contexts have no multisample buffers and no
    // multisample state (GL_MULTISAMPLE is not a capability); nothing to save.
    {GL_MULTISAMPLE_BIT, [](const Context&, AttribFrame&) {}, [](Context&, const AttribFrame&) {}},
};

}  // namespace

void pushAttrib(Context& ctx, GLbitfield mask) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (static_cast<int>(ctx.attribStack.size()) >= kMaxAttribStackDepth)
    return ctx.setError(GL_STACK_OVERFLOW);
  AttribFrame& f = ctx.attribStack.emplace_back();
  f.mask = mask;
  for (const AttribGroup& g : kAttribGroups)
    if (mask & g.bit) g.save(ctx, f);
}

void popAttrib(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (ctx.attribStack.empty()) return ctx.setError(GL_STACK_UNDERFLOW);
  const AttribFrame& f = ctx.attribStack.back();
  for (const AttribGroup& g : kAttribGroups) {
    if (f.mask & g.bit) g.restore(ctx, f);
  }
  ctx.attribStack.pop_back();
  ctx.dirty |= kDirtyAll & ~static_cast<uint32_t>(kDirtyFramebuffer);
}

}  // namespace softgl::state
