#pragma once
// A recording stand-in for the few GL entry points GLU's mipmap builders
// call: pixel-store state, proxy answers, and every glTexImage* call with the
// bytes it would unpack (tight rows, in the order GL reads them).
#include <GL/gl.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace softgl::glu_match {

struct TexImageCall {
  GLenum target = 0;
  GLint level = 0, internalFormat = 0;
  GLsizei width = 0, height = 0, depth = 0;
  GLenum format = 0, type = 0;
  bool swapBytes = false;
  std::vector<uint8_t> bytes;  // empty for a NULL image
  std::string describe() const;
  bool operator==(const TexImageCall&) const = default;
};

struct FakeGl {
  std::map<GLenum, GLint> store;  // pixel-store values
  std::vector<TexImageCall> calls;
  GLint maxSize = 64;    // proxies and GL_MAX_TEXTURE_SIZE
  GLint proxyWidth = 0;  // the last proxy's answer
  void reset();
};

FakeGl& fakeGl();

}  // namespace softgl::glu_match
