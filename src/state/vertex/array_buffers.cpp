// Arrays and indices sourced from buffer objects (GL 1.5 §2.9.1-2.9.2).
#include "state/vertex/array_buffers.hpp"

#include "state/vertex/buffer_objects.hpp"

namespace softgl::state {

namespace {

uintptr_t offsetOf(const void* p) {
  return reinterpret_cast<uintptr_t>(p);
}

// Does [offset, offset + bytes) lie inside a store of `size` bytes?
bool inside(uint64_t offset, uint64_t bytes, GLsizeiptr size) {
  const auto s = static_cast<uint64_t>(size);
  return bytes <= s && offset <= s - bytes;
}

}  // namespace

const unsigned char* arrayData(const Context& ctx, const ArrayPointer& a) {
  if (a.buffer == 0) return static_cast<const unsigned char*>(a.pointer);
  const BufferObject* obj = findBuffer(ctx, a.buffer);
  if (!obj || !obj->data) return nullptr;
  return obj->data.get() + offsetOf(a.pointer);
}

GLenum checkArrayRead(const Context& ctx, const ArrayPointer& a, int64_t lo, int64_t hi) {
  if (a.buffer == 0) return GL_NO_ERROR;
  const BufferObject* obj = findBuffer(ctx, a.buffer);
  if (!obj) return GL_NO_ERROR;  // not read (arrayData is null)
  if (obj->mapped || lo < 0) return GL_INVALID_OPERATION;
  // The last element's bytes, computed in 64 bits: indices are at most
  // 2^32 - 1 and strides at most 2^31 - 1, so nothing wraps.
  const uint64_t elementBytes = static_cast<uint64_t>(a.size) * arrayTypeBytes(a.type);
  const uint64_t first = offsetOf(a.pointer);
  const uint64_t last = static_cast<uint64_t>(hi) * arrayStride(a);
  if (first > static_cast<uint64_t>(obj->size) || !inside(first + last, elementBytes, obj->size))
    return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

const void* elementIndices(const Context& ctx, GLsizei count, GLenum type, const void* indices,
                           GLenum& error) {
  error = GL_NO_ERROR;
  if (ctx.buffers.elementArrayBuffer == 0) return indices;
  const BufferObject* obj = findBuffer(ctx, ctx.buffers.elementArrayBuffer);
  if (!obj || !obj->data || obj->mapped ||
      !inside(offsetOf(indices), static_cast<uint64_t>(count) * arrayTypeBytes(type), obj->size)) {
    error = GL_INVALID_OPERATION;
    return nullptr;
  }
  return obj->data.get() + offsetOf(indices);
}

namespace {

// Calls f on every ArrayPointer of ArrayState: keep in step when arrays are added.
template <class F>
void forEachArray(ArrayState& s, F f) {
  for (ArrayPointer* a :
       {&s.vertex, &s.normal, &s.color, &s.index, &s.edgeFlag, &s.secondaryColor, &s.fogCoord})
    f(*a);
  for (ArrayPointer& t : s.texcoord) f(t);
}

void unbind(ArrayPointer& a) {
  a.buffer = 0;
  a.pointer = nullptr;
}

}  // namespace

void detachArrays(Context& ctx, GLuint name) {
  forEachArray(ctx.arrays, [name](ArrayPointer& a) {
    if (a.buffer == name) unbind(a);
  });
}

void dropDeletedBindings(Context& ctx) {
  const auto dead = [&ctx](GLuint name) { return name != 0 && !findBuffer(ctx, name); };
  forEachArray(ctx.arrays, [&dead](ArrayPointer& a) {
    if (dead(a.buffer)) unbind(a);
  });
  if (dead(ctx.buffers.arrayBuffer)) ctx.buffers.arrayBuffer = 0;
  if (dead(ctx.buffers.elementArrayBuffer)) ctx.buffers.elementArrayBuffer = 0;
}

}  // namespace softgl::state
