// The recording GL of the libGLU comparison: the GLU libraries under test
// resolve these names to the test executable (it exports them), so both see
// the same GL.
#include "fake_gl.hpp"

#include <cstdio>
#include <cstring>

#include "glu/image_store.hpp"

namespace softgl::glu_match {

FakeGl& fakeGl() {
  static FakeGl gl;
  return gl;
}

void FakeGl::reset() {
  store = {{GL_UNPACK_ALIGNMENT, 4}, {GL_PACK_ALIGNMENT, 4}};
  calls.clear();
  proxyWidth = 0;
}

std::string TexImageCall::describe() const {
  char s[200];
  std::snprintf(s, sizeof s,
                "target 0x%x level %d %dx%dx%d format 0x%x type 0x%x swap %d, %zu bytes", target,
                level, width, height, depth, format, type, int(swapBytes), bytes.size());
  return s;
}

namespace {

GLint get(GLenum name) {
  const auto& s = fakeGl().store;
  const auto it = s.find(name);
  return it == s.end() ? 0 : it->second;
}

bool isProxy(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D ||
         target == GL_PROXY_TEXTURE_3D || target == GL_PROXY_TEXTURE_CUBE_MAP;
}

// The rows GL would read under the unpack modes, concatenated.
std::vector<uint8_t> unpackedBytes(GLsizei w, GLsizei h, GLsizei d, bool threeD, GLenum format,
                                   GLenum type, const void* data) {
  const int comps = glu::componentsOf(format);
  const auto alignment = std::size_t(get(GL_UNPACK_ALIGNMENT));
  const GLint rowLength = get(GL_UNPACK_ROW_LENGTH) > 0 ? get(GL_UNPACK_ROW_LENGTH) : w;
  const GLint rowsPerImage =
      threeD && get(GL_UNPACK_IMAGE_HEIGHT) > 0 ? get(GL_UNPACK_IMAGE_HEIGHT) : h;
  const std::size_t skipImages = threeD ? std::size_t(get(GL_UNPACK_SKIP_IMAGES)) : 0;
  std::size_t row = 0, skip = 0, copy = 0;
  if (type == GL_BITMAP) {
    row = (std::size_t(rowLength) * std::size_t(comps) + 7) / 8;
    skip = std::size_t(get(GL_UNPACK_SKIP_PIXELS)) * std::size_t(comps) / 8;
    copy = (std::size_t(w + get(GL_UNPACK_SKIP_PIXELS)) * std::size_t(comps) + 7) / 8 - skip;
  } else {
    const int elem = glu::elementBytes(type);
    const auto group = std::size_t(glu::isPackedType(type) ? elem : elem * comps);
    row = std::size_t(rowLength) * group;
    skip = std::size_t(get(GL_UNPACK_SKIP_PIXELS)) * group;
    copy = std::size_t(w) * group;
  }
  if (row % alignment) row += alignment - row % alignment;
  std::vector<uint8_t> out;
  const auto* base = static_cast<const uint8_t*>(data);
  for (GLsizei z = 0; z < d; ++z)
    for (GLsizei y = 0; y < h; ++y) {
      const uint8_t* p = base + (skipImages + std::size_t(z)) * std::size_t(rowsPerImage) * row +
                         (std::size_t(get(GL_UNPACK_SKIP_ROWS)) + std::size_t(y)) * row + skip;
      out.insert(out.end(), p, p + copy);
    }
  return out;
}

void texImage(GLenum target, GLint level, GLint internalFormat, GLsizei w, GLsizei h, GLsizei d,
              bool threeD, GLenum format, GLenum type, const void* data) {
  FakeGl& gl = fakeGl();
  if (isProxy(target)) {
    gl.proxyWidth = w <= gl.maxSize && h <= gl.maxSize && d <= gl.maxSize ? w : 0;
    return;
  }
  TexImageCall c{
      target, level, internalFormat, w, h, d, format, type, get(GL_UNPACK_SWAP_BYTES) != 0, {}};
  if (data) c.bytes = unpackedBytes(w, h, d, threeD, format, type, data);
  gl.calls.push_back(std::move(c));
}

}  // namespace

}  // namespace softgl::glu_match

using softgl::glu_match::fakeGl;

extern "C" {

void glPixelStorei(GLenum name, GLint value) {
  fakeGl().store[name] = value;
}

void glGetIntegerv(GLenum name, GLint* value) {
  if (name == GL_MAX_TEXTURE_SIZE) {
    *value = fakeGl().maxSize;
    return;
  }
  const auto& s = fakeGl().store;
  const auto it = s.find(name);
  *value = it == s.end() ? 0 : it->second;
}

const GLubyte* glGetString(GLenum) {
  return reinterpret_cast<const GLubyte*>("1.5 glu_match");
}

void glGetTexLevelParameteriv(GLenum, GLint, GLenum, GLint* value) {
  *value = fakeGl().proxyWidth;
}

void glTexImage1D(GLenum target, GLint level, GLint internalFormat, GLsizei w, GLint, GLenum format,
                  GLenum type, const void* data) {
  softgl::glu_match::texImage(target, level, internalFormat, w, 1, 1, false, format, type, data);
}

void glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei w, GLsizei h, GLint,
                  GLenum format, GLenum type, const void* data) {
  softgl::glu_match::texImage(target, level, internalFormat, w, h, 1, false, format, type, data);
}

void glTexImage3D(GLenum target, GLint level, GLint internalFormat, GLsizei w, GLsizei h, GLsizei d,
                  GLint, GLenum format, GLenum type, const void* data) {
  softgl::glu_match::texImage(target, level, internalFormat, w, h, d, true, format, type, data);
}

}  // extern "C"
