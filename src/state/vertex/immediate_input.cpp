#include "state/vertex/immediate_input.hpp"

#include <algorithm>
#include <array>
#include <bit>

#include "state/core/gl_checks.hpp"
#include "state/lists/compiled_run.hpp"
#include "state/transform/lighting.hpp"
#include "state/select_feedback/render_mode.hpp"

namespace softgl::state {

namespace {

using pipeline::Primitive;

// Bounded batches: once a glBegin/glEnd holds flushVertices vertices, the
// first whole primitives are drawn and the batch restarts with what the
// next primitives share: nothing for independent points, lines, triangles
// and quads (flushed at a multiple of their size), the last vertex of a line
// strip (its stipple continues), the first and the last of a line loop (the
// first closes it at glEnd) and of a triangle fan, the last two of a
// triangle or quad strip (flushed after an even count, so a strip's
// triangles keep their alternating order and the quads their pairs). The
// pieces make the same primitives in the same order as one batch would,
// so images, feedback and selection do not change. GL_POLYGON stays whole:
// it is one polygon, clipped as a whole, one GL_POLYGON_TOKEN in feedback.
//
// The vertex count at which `prim` may be flushed is a multiple of this
// (0: never).
uint32_t flushStep(Primitive prim) {
  switch (prim) {
    case Primitive::Lines:
    case Primitive::TriangleStrip:
    case Primitive::QuadStrip:
      return 2;
    case Primitive::Triangles:
      return 3;
    case Primitive::Quads:
      return 4;
    case Primitive::Polygon:
      return 0;
    default:  // points, line strips and loops, triangle fans
      return 1;
  }
}

void flushBatch(Context& ctx) {
  pipeline::VertexBatch& b = ctx.batch;
  const auto n = static_cast<uint32_t>(b.size());
  std::array<uint32_t, 2> keep{};
  std::size_t kept = 0;
  switch (ctx.primitive) {
    case Primitive::LineStrip:
      keep = {n - 1, 0};
      kept = 1;
      break;
    case Primitive::LineLoop:
    case Primitive::TriangleFan:
      keep = {0, n - 1};
      kept = 2;
      break;
    case Primitive::TriangleStrip:
    case Primitive::QuadStrip:
      keep = {n - 2, n - 1};
      kept = 2;
      break;
    default:
      break;
  }
  b.continuation.open = true;
  drawBatch(ctx);
  b.continuation.open = false;
  b.keepOnly(keep.data(), kept);
  const bool lines = ctx.primitive == Primitive::LineStrip || ctx.primitive == Primitive::LineLoop;
  b.continuation.strip = b.continuation.strip || lines;
  b.continuation.loopHead = ctx.primitive == Primitive::LineLoop;
}

}  // namespace

void begin(Context& ctx, GLenum mode) {
  if (mode > GL_POLYGON) return ctx.setError(GL_INVALID_ENUM);  // GL_POINTS == 0
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.insideBeginEnd = true;
  ctx.primitive = static_cast<pipeline::Primitive>(mode);
  ctx.batch.clear();
  // Which texture coordinates each vertex records: no state that decides it
  // can change before glEnd, and GL takes the current coordinates at glVertex.
  validate(ctx);
  ctx.batch.texcoordUnits = ctx.vertexPlan.texcoord.recordUnits;
}

void end(Context& ctx) {
  if (!ctx.insideBeginEnd) return ctx.setError(GL_INVALID_OPERATION);
  ctx.insideBeginEnd = false;
  drawBatch(ctx);
  ctx.batch.clear();
}

void vertex(Context& ctx, float x, float y, float z, float w) {
  // Outside Begin/End the effect is undefined (GL 1.5 §2.6.3): nothing happens.
  if (!ctx.insideBeginEnd) return;
  pipeline::VertexBatch& b = ctx.batch;
  const CurrentState& cur = ctx.current;
  b.position.emplace_back(x, y, z, w);
  b.color.push_back(cur.color);
  b.normal.push_back(cur.normal);
  b.secondaryColor.emplace_back(cur.secondaryColor);
  b.fogCoord.push_back(cur.fogCoord);
  for (unsigned m = b.texcoordUnits; m != 0; m &= m - 1) {
    const auto u = static_cast<size_t>(std::countr_zero(m));
    b.texcoord[u].push_back(cur.texcoord[u]);
  }
  b.edgeFlag.push_back(cur.edgeFlag ? 1 : 0);
  if (!b.materials.empty())
    b.materialIndex.push_back(static_cast<uint32_t>(b.materials.size() - 1));
  // At least 4 vertices, so that a restarted strip always has a new one.
  const auto n = static_cast<uint32_t>(b.size());
  if (n >= b.flushVertices && n >= 4) {
    const uint32_t step = flushStep(ctx.primitive);
    if (step != 0 && n % step == 0) flushBatch(ctx);
  }
}

void color(Context& ctx, float r, float g, float b, float a) {
  ctx.current.color = {r, g, b, a};
  if (ctx.lighting.colorMaterialEnabled) applyColorMaterial(ctx);
}

void secondaryColor(Context& ctx, float r, float g, float b) {
  ctx.current.secondaryColor = {r, g, b, 1.0f};  // alpha stays 1 (GL 1.5 §2.7)
}

void fogCoord(Context& ctx, float c) {
  ctx.current.fogCoord = c;
}

void normal(Context& ctx, float x, float y, float z) {
  ctx.current.normal = {x, y, z};
}

void texCoord(Context& ctx, int unit, float s, float t, float r, float q) {
  if (unit < 0 || unit >= kMaxTextureUnits) return ctx.setError(GL_INVALID_ENUM);
  ctx.current.texcoord[static_cast<size_t>(unit)] = {s, t, r, q};
}

void multiTexCoord(Context& ctx, GLenum target, float s, float t, float r, float q) {
  if (target < GL_TEXTURE0) return ctx.setError(GL_INVALID_ENUM);
  texCoord(ctx, static_cast<int>(target - GL_TEXTURE0), s, t, r, q);
}

void edgeFlag(Context& ctx, bool flag) {
  ctx.current.edgeFlag = flag;
}

void index(Context& ctx, float c) {
  ctx.current.index = c;
}

// GL 1.5 §2.10: Begin(POLYGON) with the four corners counter-clockwise from (x1,y1).
void rect(Context& ctx, float x1, float y1, float x2, float y2) {
  if (rejectInsideBeginEnd(ctx)) return;
  begin(ctx, GL_POLYGON);
  vertex(ctx, x1, y1, 0, 1);
  vertex(ctx, x2, y1, 0, 1);
  vertex(ctx, x2, y2, 0, 1);
  vertex(ctx, x1, y2, 0, 1);
  end(ctx);
}

// ---- compiled display-list runs ----

namespace {

// Appends vertices [from, from + count) of one attribute: the run's own values, and `now`
// (the value current) for the vertices before the run first set it.
template <class Stored, class Current>
void appendAttribute(std::vector<Stored>& dst, const RunAttribute<Stored, Current>& a,
                     const Stored& now, uint32_t from, uint32_t count) {
  const uint32_t to = from + count;
  const uint32_t own = a.set ? std::clamp(a.first, from, to) : to;
  dst.insert(dst.end(), own - from, now);
  if (own < to)
    dst.insert(dst.end(), a.values.begin() + (own - a.first), a.values.begin() + (to - a.first));
}

// What glVertex appends, for vertices [from, from + count) of the run.
void appendRun(Context& ctx, const CompiledRun& run, uint32_t from, uint32_t count) {
  pipeline::VertexBatch& b = ctx.batch;
  const CurrentState& cur = ctx.current;
  b.position.insert(b.position.end(), run.position.begin() + from,
                    run.position.begin() + from + count);
  appendAttribute(b.color, run.color, cur.color, from, count);
  appendAttribute(b.normal, run.normal, cur.normal, from, count);
  appendAttribute(b.secondaryColor, run.secondaryColor, glm::vec3(cur.secondaryColor), from,
                  count);
  appendAttribute(b.fogCoord, run.fogCoord, cur.fogCoord, from, count);
  for (unsigned m = b.texcoordUnits; m != 0; m &= m - 1) {
    const auto u = static_cast<size_t>(std::countr_zero(m));
    appendAttribute(b.texcoord[u], run.texcoord[u], cur.texcoord[u], from, count);
  }
  const uint8_t edge = cur.edgeFlag ? 1 : 0;
  appendAttribute(b.edgeFlag, run.edgeFlag, edge, from, count);
}

// The run's value of `a` at vertex k (in the batch's form), or with k == run.size() the value
// the run leaves current; false where the run has not set `a` by then.
template <class Stored, class Current>
bool valueAt(const RunAttribute<Stored, Current>& a, const CompiledRun& run, uint32_t k,
             Stored& out) {
  if (!a.set || (k < run.size() && k < a.first)) return false;
  out = k == run.size() ? static_cast<Stored>(a.last) : a.values[k - a.first];
  return true;
}

// Sets the current attributes to what the run's closures leave at vertex k (after its
// glVertex), or with k == run.size() at glEnd; through the functions the closures call, so
// that colour material follows the colour.
void setCurrentAt(Context& ctx, const CompiledRun& run, uint32_t k) {
  glm::vec4 v4;
  glm::vec3 v3;
  float f;
  uint8_t e;
  if (valueAt(run.color, run, k, v4)) color(ctx, v4.r, v4.g, v4.b, v4.a);
  if (valueAt(run.normal, run, k, v3)) normal(ctx, v3.x, v3.y, v3.z);
  if (valueAt(run.secondaryColor, run, k, v3)) secondaryColor(ctx, v3.r, v3.g, v3.b);
  if (valueAt(run.fogCoord, run, k, f)) fogCoord(ctx, f);
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (valueAt(run.texcoord[static_cast<size_t>(u)], run, k, v4))
      texCoord(ctx, u, v4.s, v4.t, v4.p, v4.q);
  if (valueAt(run.edgeFlag, run, k, e)) edgeFlag(ctx, e != 0);
  if (run.index.set && k == run.size()) index(ctx, run.index.last);  // no vertex records it
}

}  // namespace

bool replayRun(Context& ctx, const CompiledRun& run) {
  if (ctx.insideBeginEnd) return false;
  begin(ctx, run.mode);
  pipeline::VertexBatch& b = ctx.batch;
  const uint32_t step = flushStep(ctx.primitive);
  for (uint32_t done = 0, n = run.size(); done < n;) {
    uint32_t count = n - done;
    if (step != 0) {
      // glVertex draws the batch when it reaches the first multiple of `step` from
      // flushVertices (and 4) on: append up to there.
      const auto have = static_cast<uint32_t>(b.size());
      const uint32_t at = std::max({b.flushVertices, 4u, have + 1});
      count = std::min(count, (at + step - 1) / step * step - have);
    }
    appendRun(ctx, run, done, count);
    done += count;
    const auto size = static_cast<uint32_t>(b.size());
    if (step != 0 && size >= b.flushVertices && size >= 4 && size % step == 0) {
      setCurrentAt(ctx, run, done - 1);  // as the closures leave them at this glVertex
      flushBatch(ctx);
    }
  }
  setCurrentAt(ctx, run, run.size());
  end(ctx);
  return true;
}

}  // namespace softgl::state
