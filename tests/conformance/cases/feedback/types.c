/* Feedback of one point in each vertex type (GL_2D .. GL_4D_COLOR_TEXTURE): window x, y, z,
 * clip w, colour and texture coordinates, and glRenderMode's count of values. */
#include "case.h"

static const GLenum kTypes[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE,
                                GL_4D_COLOR_TEXTURE};
static const char* kNames[] = {"GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE",
                               "GL_4D_COLOR_TEXTURE"};

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  GLfloat buf[64];
  for (int t = 0; t < 5; ++t) {
    glFeedbackBuffer(64, kTypes[t], buf);
    GLint v;
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
    log_int("GL_FEEDBACK_BUFFER_TYPE matches", v == (GLint)kTypes[t]);
    glRenderMode(GL_FEEDBACK);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glTexCoord4f(0.5f, 2.0f, -1.0f, 2.0f);
    glBegin(GL_POINTS);
    glVertex3f(0.5f, -0.25f, -2.0f);
    glEnd();
    GLint n = glRenderMode(GL_RENDER);
    log_int(kNames[t], n);
    if (n > 0) log_floats("values", n, buf);
  }
  GLint size;
  glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &size);
  log_int("GL_FEEDBACK_BUFFER_SIZE", size);
  void* p = 0;
  glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
  log_int("GL_FEEDBACK_BUFFER_POINTER is the buffer", p == (void*)buf);
  log_error("after feedback");
  return case_finish();
}
