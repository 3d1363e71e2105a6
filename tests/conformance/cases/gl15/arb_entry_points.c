/* A program written against GL_ARB_vertex_buffer_object and GL_ARB_occlusion_query fetches the
 * ARB entry points with OSMesaGetProcAddress and draws with them. */
#define GL_GLEXT_PROTOTYPES
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 64, 64);
  case_pixel_projection();
  glClear(GL_COLOR_BUFFER_BIT);
  PFNGLGENBUFFERSARBPROC gen = (PFNGLGENBUFFERSARBPROC)OSMesaGetProcAddress("glGenBuffersARB");
  PFNGLBINDBUFFERARBPROC bind = (PFNGLBINDBUFFERARBPROC)OSMesaGetProcAddress("glBindBufferARB");
  PFNGLBUFFERDATAARBPROC data = (PFNGLBUFFERDATAARBPROC)OSMesaGetProcAddress("glBufferDataARB");
  PFNGLDELETEBUFFERSARBPROC del =
      (PFNGLDELETEBUFFERSARBPROC)OSMesaGetProcAddress("glDeleteBuffersARB");
  PFNGLGENQUERIESARBPROC genq = (PFNGLGENQUERIESARBPROC)OSMesaGetProcAddress("glGenQueriesARB");
  PFNGLBEGINQUERYARBPROC beginq = (PFNGLBEGINQUERYARBPROC)OSMesaGetProcAddress("glBeginQueryARB");
  PFNGLENDQUERYARBPROC endq = (PFNGLENDQUERYARBPROC)OSMesaGetProcAddress("glEndQueryARB");
  PFNGLGETQUERYOBJECTUIVARBPROC result =
      (PFNGLGETQUERYOBJECTUIVARBPROC)OSMesaGetProcAddress("glGetQueryObjectuivARB");
  if (!gen || !bind || !data || !del || !genq || !beginq || !endq || !result) {
    log_str("missing entry points", "yes");
    return case_finish();
  }
  static const GLfloat v[] = {8, 8, 56, 8, 56, 56, 8, 56};
  GLuint buf, q;
  gen(1, &buf);
  bind(GL_ARRAY_BUFFER_ARB, buf);
  data(GL_ARRAY_BUFFER_ARB, sizeof v, v, GL_STATIC_DRAW_ARB);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, 0);
  genq(1, &q);
  beginq(GL_SAMPLES_PASSED_ARB, q);
  glColor3f(0.3f, 0.6f, 0.9f);
  glDrawArrays(GL_QUADS, 0, 4);
  endq(GL_SAMPLES_PASSED_ARB);
  GLuint n = 0;
  result(q, GL_QUERY_RESULT_ARB, &n);
  log_int("samples of the 48x48 quad", (GLint)n);
  log_error("after the ARB calls");
  del(1, &buf);
  return case_finish();
}
