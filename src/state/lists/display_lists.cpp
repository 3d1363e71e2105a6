#include "state/lists/display_lists.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "state/core/gl_checks.hpp"
#include "state/lists/list_compile.hpp"
#include "state/vertex/immediate_input.hpp"

namespace softgl::state {

void newList(Context& ctx, GLuint list, GLenum mode) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (list == 0) {
    ctx.setError(GL_INVALID_VALUE);
    return;
  }
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) {
    ctx.setError(GL_INVALID_ENUM);
    return;
  }
  if (ctx.lists.compiling) {
    ctx.setError(GL_INVALID_OPERATION);
    return;
  }
  ctx.lists.compiling = true;
  ctx.lists.compileMode = mode;
  ctx.lists.compilingName = list;
  ctx.lists.pending = DisplayList{};
  resetRecorder(ctx.lists);
}

void endList(Context& ctx) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (!ctx.lists.compiling) {
    ctx.setError(GL_INVALID_OPERATION);
    return;
  }
  // The new list replaces the old one only now (§5.4: a list being compiled
  // does not exist until EndList), even if glDeleteLists removed the name
  // meanwhile.
  resetRecorder(ctx.lists);  // a glBegin without its glEnd in this list stays closures
  auto list = std::make_shared<const DisplayList>(std::move(ctx.lists.pending));
  {
    ListTable& table = *ctx.lists.table;
    const std::lock_guard<std::mutex> lock(table.mutex);
    table.lists[ctx.lists.compilingName] = std::move(list);
  }
  ctx.lists.pending = DisplayList{};
  ctx.lists.compiling = false;
  ctx.lists.compileMode = GL_COMPILE;
  ctx.lists.compilingName = 0;
}

void callList(Context& ctx, GLuint list) {
  if (ctx.lists.callDepth >= kMaxListNesting) return;
  std::shared_ptr<const DisplayList> held;
  {
    ListTable& table = *ctx.lists.table;
    const std::lock_guard<std::mutex> lock(table.mutex);
    const auto it = table.lists.find(list);
    if (it == table.lists.end() || !it->second) return;
    held = it->second;
  }
  // Held, the list outlives its execution whatever another context does.
  const DisplayList& dl = *held;
  ++ctx.lists.callDepth;
  auto run = dl.runs.begin();
  const auto runsEnd = ctx.lists.replayRuns ? dl.runs.end() : dl.runs.begin();
  for (std::size_t i = 0; i < dl.commands.size();) {
    if (run != runsEnd && run->firstCommand == i) {
      const CompiledRun& r = *run++;
      if (replayRun(ctx, r)) {
        i = r.endCommand;
        continue;
      }
    }
    dl.commands[i++](ctx);
  }
  --ctx.lists.callDepth;
}

void callListOffsets(Context& ctx, GLenum error, std::span<const GLuint> offsets) {
  if (error != GL_NO_ERROR) {
    ctx.setError(error);
    return;
  }
  for (const GLuint offset : offsets) {
    // The base is read per name: a list called here may change it (§5.4).
    callList(ctx, ctx.lists.base + offset);
  }
}

namespace {

template <typename T>
void decodeScalars(GLsizei n, const void* lists, std::vector<GLuint>& offsets) {
  const auto* bytes = static_cast<const unsigned char*>(lists);
  for (GLsizei i = 0; i < n; ++i) {
    T v;
    std::memcpy(&v, bytes + static_cast<std::size_t>(i) * sizeof(T), sizeof(T));
    if constexpr (std::is_floating_point_v<T>) {
      // GL_FLOAT names are converted to integers (GL 1.5 table 5.1); names
      // beyond any list (NaN, huge) become 0, which is never a list.
      const bool representable = std::isfinite(v) && std::fabs(v) < 4294967296.0f;
      offsets.push_back(representable ? static_cast<GLuint>(static_cast<int64_t>(v)) : 0u);
    } else {
      offsets.push_back(static_cast<GLuint>(v));
    }
  }
}

// GL_2_BYTES, GL_3_BYTES, GL_4_BYTES: big-endian unsigned groups of bytes.
void decodeByteGroups(GLsizei n, int groupSize, const void* lists, std::vector<GLuint>& offsets) {
  const auto* bytes = static_cast<const GLubyte*>(lists);
  for (GLsizei i = 0; i < n; ++i) {
    GLuint v = 0;
    for (int b = 0; b < groupSize; ++b)
      v = (v << 8) | bytes[static_cast<std::size_t>(i) * groupSize + b];
    offsets.push_back(v);
  }
}

}  // namespace

GLenum decodeListNames(GLsizei n, GLenum type, const void* lists, std::vector<GLuint>& offsets) {
  offsets.clear();
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
    case GL_2_BYTES:
    case GL_3_BYTES:
    case GL_4_BYTES:
      break;
    default:
      return GL_INVALID_ENUM;
  }
  if (n < 0) return GL_INVALID_VALUE;  // after the type, as Mesa orders them
  if (n == 0 || lists == nullptr) return GL_NO_ERROR;
  offsets.reserve(static_cast<std::size_t>(n));
  switch (type) {
    case GL_BYTE:
      decodeScalars<GLbyte>(n, lists, offsets);
      break;
    case GL_UNSIGNED_BYTE:
      decodeScalars<GLubyte>(n, lists, offsets);
      break;
    case GL_SHORT:
      decodeScalars<GLshort>(n, lists, offsets);
      break;
    case GL_UNSIGNED_SHORT:
      decodeScalars<GLushort>(n, lists, offsets);
      break;
    case GL_INT:
      decodeScalars<GLint>(n, lists, offsets);
      break;
    case GL_UNSIGNED_INT:
      decodeScalars<GLuint>(n, lists, offsets);
      break;
    case GL_FLOAT:
      decodeScalars<GLfloat>(n, lists, offsets);
      break;
    case GL_2_BYTES:
      decodeByteGroups(n, 2, lists, offsets);
      break;
    case GL_3_BYTES:
      decodeByteGroups(n, 3, lists, offsets);
      break;
    default:
      decodeByteGroups(n, 4, lists, offsets);
      break;
  }
  return GL_NO_ERROR;
}

void listBase(Context& ctx, GLuint base) {
  if (rejectInsideBeginEnd(ctx)) return;
  ctx.lists.base = base;
}

GLuint genLists(Context& ctx, GLsizei range) {
  if (rejectInsideBeginEnd(ctx)) return 0;
  if (range < 0) {
    ctx.setError(GL_INVALID_VALUE);
    return 0;
  }
  if (range == 0) return 0;
  ListTable& lists = *ctx.lists.table;
  const std::lock_guard<std::mutex> lock(lists.mutex);
  auto& table = lists.lists;
  const uint64_t count = static_cast<uint64_t>(range);
  // First fit from name 1: restart past any used name inside the candidate block.
  uint64_t first = 1;
  while (first + count - 1 <= 0xFFFFFFFFull) {
    uint64_t used = 0;
    for (uint64_t n = first + count; n-- > first;) {
      if (table.count(static_cast<GLuint>(n))) {
        used = n;
        break;
      }
    }
    if (used == 0) {
      // §5.4: GenLists creates an empty list for each name it returns.
      for (uint64_t n = first; n < first + count; ++n) table[static_cast<GLuint>(n)];
      return static_cast<GLuint>(first);
    }
    first = used + 1;
  }
  return 0;  // no block of that size is free
}

void deleteLists(Context& ctx, GLuint list, GLsizei range) {
  if (rejectInsideBeginEnd(ctx)) return;
  if (range < 0) {
    ctx.setError(GL_INVALID_VALUE);
    return;
  }
  ListTable& lists = *ctx.lists.table;
  const std::lock_guard<std::mutex> lock(lists.mutex);
  auto& table = lists.lists;
  const uint64_t first = list;
  const uint64_t last = std::min<uint64_t>(first + static_cast<uint64_t>(range), 0x100000000ull);
  if (last - first > table.size()) {
    // A huge range: walk the defined lists instead of every name.
    std::erase_if(table, [&](const auto& kv) { return kv.first >= first && kv.first < last; });
    return;
  }
  for (uint64_t n = first; n < last; ++n) table.erase(static_cast<GLuint>(n));
}

GLboolean isList(Context& ctx, GLuint list) {
  if (rejectInsideBeginEnd(ctx)) return GL_FALSE;
  ListTable& table = *ctx.lists.table;
  const std::lock_guard<std::mutex> lock(table.mutex);
  return table.lists.count(list) ? GL_TRUE : GL_FALSE;
}

}  // namespace softgl::state
