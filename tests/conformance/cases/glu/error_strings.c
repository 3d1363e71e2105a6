/* gluErrorString knows the GL and GLU error codes; gluGetString gives a version and extensions. */
#include <GL/glu.h>
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  static const GLenum codes[6] = {GL_NO_ERROR,          GL_INVALID_ENUM,  GL_INVALID_VALUE,
                                  GL_INVALID_OPERATION, GLU_INVALID_ENUM, GLU_OUT_OF_MEMORY};
  for (int i = 0; i < 6; ++i) log_int("gluErrorString non-NULL", gluErrorString(codes[i]) != NULL);
  const char* v = (const char*)gluGetString(GLU_VERSION);
  log_int("GLU_VERSION starts with 1.", v != NULL && v[0] == '1' && v[1] == '.');
  log_int("GLU_EXTENSIONS non-NULL", gluGetString(GLU_EXTENSIONS) != NULL);
  return case_finish();
}
