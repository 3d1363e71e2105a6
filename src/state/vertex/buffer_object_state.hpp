#pragma once
// Buffer objects (GL 1.5 §2.9) and occlusion queries (GL 1.5 §4.1.6).
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <unordered_set>

#include "state/core/gl_types.hpp"

namespace softgl::state {

// The data store and the state of table 2.8. The store is calloc'ed: large
// stores cost no memory until they are touched, and bytes never written read
// back as zero (deterministic where GL leaves the contents undefined).
struct BufferObject {
  struct Free {
    void operator()(unsigned char* p) const { std::free(p); }
  };
  std::unique_ptr<unsigned char[], Free> data;
  GLsizeiptr size = 0;
  GLenum usage = GL_STATIC_DRAW;
  GLenum access = GL_READ_WRITE;
  bool mapped = false;
};

// Buffer objects are shared between contexts that share display lists
// (GL 1.5 appendix D); names from glGenBuffers are reserved until deleted
// and become objects when first bound. Contexts sharing it may be current in
// different threads: every access to the tables holds `mutex` (a buffer's
// contents are the application's to synchronise, GL 1.5 appendix D).
struct BufferNamespace {
  std::mutex mutex;
  std::unordered_map<GLuint, std::unique_ptr<BufferObject>> objects;
  std::unordered_set<GLuint> reserved;  // generated, not yet bound
};

// An occlusion query object (created by its first glBeginQuery).
struct QueryObject {
  uint64_t samples = 0;  // GL_QUERY_RESULT of the last completed query
};

struct BufferObjectState {
  std::shared_ptr<BufferNamespace> names = std::make_shared<BufferNamespace>();
  GLuint arrayBuffer = 0;         // GL_ARRAY_BUFFER_BINDING
  GLuint elementArrayBuffer = 0;  // GL_ELEMENT_ARRAY_BUFFER_BINDING

  // Query objects are per context (not in appendix D's shared list).
  std::unordered_map<GLuint, QueryObject> queries;
  std::unordered_set<GLuint> reservedQueries;
  GLuint activeQuery = 0;        // GL_CURRENT_QUERY of GL_SAMPLES_PASSED
  uint64_t queryStartCount = 0;  // rasterizer's fragment count at glBeginQuery
};

}  // namespace softgl::state
