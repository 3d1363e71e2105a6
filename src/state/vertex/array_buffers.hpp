#pragma once
// Arrays and indices sourced from buffer objects (GL 1.5 §2.9.1-2.9.2).
//
// A gl*Pointer call captures GL_ARRAY_BUFFER_BINDING; with a buffer the
// pointer is an offset into its store. A draw never reads outside a store:
// we chose to make a draw whose elements (or indices) reach past the end of
// a store an error, GL_INVALID_OPERATION, with nothing drawn (the
// specification leaves the result undefined), and a draw that sources a
// mapped buffer is GL_INVALID_OPERATION.
//
// GL_CLIENT_VERTEX_ARRAY_BIT (tables 6.7-6.8) covers the per-array bindings
// (ArrayPointer::buffer, inside ArrayState) and also BufferObjectState's
// arrayBuffer and elementArrayBuffer: glPushClientAttrib saves those two
// beside ArrayState.
#include <cstddef>
#include <cstdint>

#include "state/core/context.hpp"

namespace softgl::state {

// Bytes of one component of an array type.
inline size_t arrayTypeBytes(GLenum type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
      return 2;
    case GL_DOUBLE:
      return 8;
    default:
      return 4;
  }
}

// Bytes from one element to the next.
inline size_t arrayStride(const ArrayPointer& a) {
  return a.stride != 0 ? static_cast<size_t>(a.stride)
                       : static_cast<size_t>(a.size) * arrayTypeBytes(a.type);
}

// Where element 0 of the array is: its pointer in client memory, or the
// pointer as an offset into its buffer's store. Null when there is nothing
// to read (no pointer, or a buffer deleted in another context).
const unsigned char* arrayData(const Context& ctx, const ArrayPointer& a);

// GL_NO_ERROR when elements lo..hi (lo <= hi) of the array can be read:
// client memory, or inside an unmapped store; else GL_INVALID_OPERATION.
GLenum checkArrayRead(const Context& ctx, const ArrayPointer& a, int64_t lo, int64_t hi);

// The indices of glDrawElements: client memory, or `indices` as an offset
// into the bound element array buffer. Sets `error` (GL_INVALID_OPERATION:
// mapped, or count indices reach past the store) and returns null then.
const void* elementIndices(const Context& ctx, GLsizei count, GLenum type, const void* indices,
                           GLenum& error);

// Deleting buffer `name` resets every array binding to it in this context
// to 0; the array's pointer (an offset into the dead store) becomes null so
// that it is never read as a client address.
void detachArrays(Context& ctx, GLuint name);

// After glPopClientAttrib: a restored binding (array or GL_ARRAY_BUFFER /
// GL_ELEMENT_ARRAY_BUFFER) to a buffer deleted since the push becomes 0, as
// the deletion would have made it.
void dropDeletedBindings(Context& ctx);

}  // namespace softgl::state
