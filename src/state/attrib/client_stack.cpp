#include "state/attrib/client_stack.hpp"

#include "state/core/gl_checks.hpp"
#include "state/vertex/array_buffers.hpp"

namespace softgl::state {

namespace {

// One entry per glPushClientAttrib group bit; the one place to add client
// state (e.g. buffer bindings of GL_CLIENT_VERTEX_ARRAY_BIT) to a group.
struct ClientAttribGroup {
  GLbitfield bit;
  void (*save)(const Context&, ClientAttribFrame&);
  void (*restore)(Context&, const ClientAttribFrame&);
};

constexpr ClientAttribGroup kClientAttribGroups[] = {
    {GL_CLIENT_PIXEL_STORE_BIT,
     [](const Context& c, ClientAttribFrame& f) { f.pixelStore = c.pixelStore; },
     [](Context& c, const ClientAttribFrame& f) { c.pixelStore = f.pixelStore; }},
    {GL_CLIENT_VERTEX_ARRAY_BIT,
     [](const Context& c, ClientAttribFrame& f) {
       f.arrays = c.arrays;
       f.arrayBuffer = c.buffers.arrayBuffer;
       f.elementArrayBuffer = c.buffers.elementArrayBuffer;
     },
     [](Context& c, const ClientAttribFrame& f) {
       c.arrays = f.arrays;
       c.buffers.arrayBuffer = f.arrayBuffer;
       c.buffers.elementArrayBuffer = f.elementArrayBuffer;
       dropDeletedBindings(c);
     }},
};

}  // namespace

// Client state commands are not allowed between Begin and End either
// (GL 1.5 §2.6.3 lists what is).
void pushClientAttrib(Context& ctx, GLbitfield mask) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (static_cast<int>(ctx.clientAttribStack.size()) >= kMaxClientAttribStackDepth)
    return ctx.setError(GL_STACK_OVERFLOW);
  ClientAttribFrame& f = ctx.clientAttribStack.emplace_back();
  f.mask = mask;
  for (const ClientAttribGroup& g : kClientAttribGroups)
    if (mask & g.bit) g.save(ctx, f);
}

void popClientAttrib(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (ctx.clientAttribStack.empty()) return ctx.setError(GL_STACK_UNDERFLOW);
  const ClientAttribFrame& f = ctx.clientAttribStack.back();
  for (const ClientAttribGroup& g : kClientAttribGroups)
    if (f.mask & g.bit) g.restore(ctx, f);
  ctx.clientAttribStack.pop_back();
}

}  // namespace softgl::state
