// gluErrorString, gluGetString and gluCheckExtension (GLU 1.3 §2, §3).
#include <GL/glu.h>

#include <string_view>

namespace {

struct ErrorText {
  GLenum code;
  const char* text;
};

// The GL errors (GL 1.5 §2.5) and the GLU errors, worded as libGLU words them.
constexpr ErrorText kErrors[] = {
    {GL_NO_ERROR, "no error"},
    {GL_INVALID_ENUM, "invalid enumerant"},
    {GL_INVALID_VALUE, "invalid value"},
    {GL_INVALID_OPERATION, "invalid operation"},
    {GL_STACK_OVERFLOW, "stack overflow"},
    {GL_STACK_UNDERFLOW, "stack underflow"},
    {GL_OUT_OF_MEMORY, "out of memory"},
    {GL_TABLE_TOO_LARGE, "table too large"},
    {GLU_INVALID_ENUM, "invalid enumerant"},
    {GLU_INVALID_VALUE, "invalid value"},
    {GLU_OUT_OF_MEMORY, "out of memory"},
    {GLU_INCOMPATIBLE_GL_VERSION, "incompatible gl version"},
    {GLU_INVALID_OPERATION, "invalid operation"},
};

const GLubyte* bytes(const char* s) {
  return reinterpret_cast<const GLubyte*>(s);
}

}  // namespace

extern "C" {

GLAPI const GLubyte* GLAPIENTRY gluErrorString(GLenum error) {
  for (const ErrorText& e : kErrors)
    if (e.code == error) return bytes(e.text);
  return nullptr;
}

GLAPI const GLubyte* GLAPIENTRY gluGetString(GLenum name) {
  switch (name) {
    case GLU_VERSION:
      return bytes("1.3");
    // No GLU extension is implemented (the tessellator and NURBS are not).
    case GLU_EXTENSIONS:
      return bytes("");
    default:
      return nullptr;
  }
}

GLAPI GLboolean GLAPIENTRY gluCheckExtension(const GLubyte* extName, const GLubyte* extString) {
  if (!extName || !extString) return GL_FALSE;
  const std::string_view name(reinterpret_cast<const char*>(extName));
  std::string_view list(reinterpret_cast<const char*>(extString));
  if (name.empty() || name.find(' ') != std::string_view::npos) return GL_FALSE;
  // Whole, space-separated names only: "GL_EXT_foo" must not match "GL_EXT_foobar".
  while (!list.empty()) {
    const std::size_t space = list.find(' ');
    if (list.substr(0, space) == name) return GL_TRUE;
    if (space == std::string_view::npos) break;
    list.remove_prefix(space + 1);
  }
  return GL_FALSE;
}

}  // extern "C"
