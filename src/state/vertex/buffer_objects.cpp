// Buffer objects (GL 1.5 §2.9): names, bindings, data stores and mapping.
// Errors come in the order Mesa raises them: target, then the binding, then
// the arguments, then the mapping state.
#include "state/vertex/buffer_objects.hpp"

#include <cstring>

#include "state/core/gl_checks.hpp"
#include "state/vertex/array_buffers.hpp"

namespace softgl::state {

namespace {

// Generated names and objects together may not grow past this: a huge
// glGenBuffers count is GL_OUT_OF_MEMORY instead of unbounded memory.
constexpr size_t kMaxBufferNames = size_t{1} << 24;

GLuint* bindingFor(Context& ctx, GLenum target) {
  switch (target) {
    case GL_ARRAY_BUFFER:
      return &ctx.buffers.arrayBuffer;
    case GL_ELEMENT_ARRAY_BUFFER:
      return &ctx.buffers.elementArrayBuffer;
    default:
      return nullptr;
  }
}

BufferObject* findObject(Context& ctx, GLuint name) {
  BufferNamespace& ns = *ctx.buffers.names;
  const std::lock_guard<std::mutex> lock(ns.mutex);
  const auto it = ns.objects.find(name);
  return it == ns.objects.end() ? nullptr : it->second.get();
}

// The object bound to target, or null after raising the error: an unknown
// target is GL_INVALID_ENUM, no buffer bound GL_INVALID_OPERATION.
BufferObject* boundObject(Context& ctx, GLenum target) {
  const GLuint* binding = bindingFor(ctx, target);
  if (!binding) {
    ctx.setError(GL_INVALID_ENUM);
    return nullptr;
  }
  BufferObject* obj = *binding != 0 ? findObject(ctx, *binding) : nullptr;
  if (!obj) ctx.setError(GL_INVALID_OPERATION);
  return obj;
}

bool validUsage(GLenum usage) {
  switch (usage) {
    case GL_STREAM_DRAW:
    case GL_STREAM_READ:
    case GL_STREAM_COPY:
    case GL_STATIC_DRAW:
    case GL_STATIC_READ:
    case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW:
    case GL_DYNAMIC_READ:
    case GL_DYNAMIC_COPY:
      return true;
    default:
      return false;
  }
}

bool validAccess(GLenum access) {
  return access == GL_READ_ONLY || access == GL_WRITE_ONLY || access == GL_READ_WRITE;
}

// The range checks of glBufferSubData and glGetBufferSubData (§2.9.1).
bool rangeOk(Context& ctx, const BufferObject& obj, GLintptr offset, GLsizeiptr size) {
  if (size < 0 || offset < 0 || size > obj.size || offset > obj.size - size) {
    ctx.setError(GL_INVALID_VALUE);
    return false;
  }
  if (obj.mapped) {
    ctx.setError(GL_INVALID_OPERATION);
    return false;
  }
  return true;
}

}  // namespace

const BufferObject* findBuffer(const Context& ctx, GLuint name) {
  if (name == 0) return nullptr;
  BufferNamespace& ns = *ctx.buffers.names;
  const std::lock_guard<std::mutex> lock(ns.mutex);
  const auto it = ns.objects.find(name);
  return it == ns.objects.end() ? nullptr : it->second.get();
}

void genBuffers(Context& ctx, GLsizei n, GLuint* buffers) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (n < 0) return ctx.setError(GL_INVALID_VALUE);
  if (!buffers || n == 0) return;
  BufferNamespace& ns = *ctx.buffers.names;
  const std::lock_guard<std::mutex> lock(ns.mutex);
  if (static_cast<size_t>(n) > kMaxBufferNames - ns.objects.size() - ns.reserved.size())
    return ctx.setError(GL_OUT_OF_MEMORY);
  // The lowest unused names, in increasing order.
  GLuint candidate = 1;
  for (GLsizei i = 0; i < n; ++i) {
    while (ns.objects.count(candidate) || ns.reserved.count(candidate)) ++candidate;
    ns.reserved.insert(candidate);
    buffers[i] = candidate++;
  }
}

void deleteBuffers(Context& ctx, GLsizei n, const GLuint* buffers) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (n < 0) return ctx.setError(GL_INVALID_VALUE);
  if (!buffers) return;
  BufferNamespace& ns = *ctx.buffers.names;
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint name = buffers[i];
    if (name == 0) continue;
    {
      const std::lock_guard<std::mutex> lock(ns.mutex);
      ns.reserved.erase(name);
      if (ns.objects.erase(name) == 0) continue;
    }
    // Deleting a bound (or mapped) buffer unbinds it from this context's
    // bindings, the arrays' included, and unmaps it (§2.9).
    if (ctx.buffers.arrayBuffer == name) ctx.buffers.arrayBuffer = 0;
    if (ctx.buffers.elementArrayBuffer == name) ctx.buffers.elementArrayBuffer = 0;
    detachArrays(ctx, name);
  }
}

GLboolean isBuffer(Context& ctx, GLuint buffer) {
  if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
  return findBuffer(ctx, buffer) ? GL_TRUE : GL_FALSE;
}

void bindBuffer(Context& ctx, GLenum target, GLuint buffer) {
  if (rejectInsideBeginEnd(ctx)) return;
  GLuint* binding = bindingFor(ctx, target);
  if (!binding) return ctx.setError(GL_INVALID_ENUM);
  if (buffer != 0) {
    // Any unused name becomes a new, empty object (§2.9: names need not
    // come from glGenBuffers).
    BufferNamespace& ns = *ctx.buffers.names;
    const std::lock_guard<std::mutex> lock(ns.mutex);
    if (!ns.objects.count(buffer)) {
      if (ns.objects.size() + ns.reserved.size() >= kMaxBufferNames)
        return ctx.setError(GL_OUT_OF_MEMORY);
      ns.reserved.erase(buffer);
      ns.objects.emplace(buffer, std::make_unique<BufferObject>());
    }
  }
  *binding = buffer;
}

void bufferData(Context& ctx, GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  if (rejectInsideBeginEnd(ctx)) return;
  BufferObject* obj = boundObject(ctx, target);
  if (!obj) return;
  if (size < 0) return ctx.setError(GL_INVALID_VALUE);
  if (!validUsage(usage)) return ctx.setError(GL_INVALID_ENUM);
  if (size > kMaxBufferBytes) return ctx.setError(GL_OUT_OF_MEMORY);
  // One byte at least, so that a zero-sized store still has an address to map.
  auto* store = static_cast<unsigned char*>(std::calloc(static_cast<size_t>(size) + 1, 1));
  if (!store) return ctx.setError(GL_OUT_OF_MEMORY);
  if (data && size > 0) std::memcpy(store, data, static_cast<size_t>(size));
  // A new store replaces the old one and ends any mapping (table 2.9).
  obj->data.reset(store);
  obj->size = size;
  obj->usage = usage;
  obj->access = GL_READ_WRITE;
  obj->mapped = false;
}

void bufferSubData(Context& ctx, GLenum target, GLintptr offset, GLsizeiptr size,
                   const void* data) {
  if (rejectInsideBeginEnd(ctx)) return;
  BufferObject* obj = boundObject(ctx, target);
  if (!obj || !rangeOk(ctx, *obj, offset, size)) return;
  if (data && size > 0) std::memcpy(obj->data.get() + offset, data, static_cast<size_t>(size));
}

void getBufferSubData(Context& ctx, GLenum target, GLintptr offset, GLsizeiptr size, void* data) {
  if (rejectInsideBeginEnd(ctx)) return;
  BufferObject* obj = boundObject(ctx, target);
  if (!obj || !rangeOk(ctx, *obj, offset, size)) return;
  if (data && size > 0) std::memcpy(data, obj->data.get() + offset, static_cast<size_t>(size));
}

void* mapBuffer(Context& ctx, GLenum target, GLenum access) {
  if (rejectInsideBeginEnd(ctx)) return nullptr;
  if (!validAccess(access)) {
    ctx.setError(GL_INVALID_ENUM);
    return nullptr;
  }
  BufferObject* obj = boundObject(ctx, target);
  if (!obj) return nullptr;
  if (obj->mapped) {
    ctx.setError(GL_INVALID_OPERATION);
    return nullptr;
  }
  // A buffer that never had glBufferData has a zero-sized store.
  if (!obj->data) {
    auto* store = static_cast<unsigned char*>(std::calloc(1, 1));
    if (!store) {
      ctx.setError(GL_OUT_OF_MEMORY);
      return nullptr;
    }
    obj->data.reset(store);
  }
  // The store itself is the mapping: it cannot move or be lost while mapped,
  // so glUnmapBuffer never has to report corrupted contents.
  obj->mapped = true;
  obj->access = access;
  return obj->data.get();
}

GLboolean unmapBuffer(Context& ctx, GLenum target) {
  if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
  BufferObject* obj = boundObject(ctx, target);
  if (!obj) return GL_FALSE;
  if (!obj->mapped) {
    ctx.setError(GL_INVALID_OPERATION);
    return GL_FALSE;
  }
  obj->mapped = false;
  return GL_TRUE;
}

void getBufferParameteriv(Context& ctx, GLenum target, GLenum pname, GLint* params) {
  if (rejectInsideBeginEnd(ctx)) return;
  const BufferObject* obj = boundObject(ctx, target);
  if (!obj) return;
  GLint v = 0;
  switch (pname) {
    case GL_BUFFER_SIZE:
      v = static_cast<GLint>(obj->size);  // at most kMaxBufferBytes: fits
      break;
    case GL_BUFFER_USAGE:
      v = static_cast<GLint>(obj->usage);
      break;
    case GL_BUFFER_ACCESS:
      v = static_cast<GLint>(obj->access);
      break;
    case GL_BUFFER_MAPPED:
      v = obj->mapped ? GL_TRUE : GL_FALSE;
      break;
    default:
      return ctx.setError(GL_INVALID_ENUM);
  }
  if (params) *params = v;
}

void getBufferPointerv(Context& ctx, GLenum target, GLenum pname, void** params) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (pname != GL_BUFFER_MAP_POINTER) return ctx.setError(GL_INVALID_ENUM);
  const BufferObject* obj = boundObject(ctx, target);
  if (!obj) return;
  if (params) *params = obj->mapped ? obj->data.get() : nullptr;
}

}  // namespace softgl::state
