/* OSMesaGetProcAddress finds GL and OSMesa entry points and returns NULL for unknown names. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  typedef void (*clear_color_fn)(GLclampf, GLclampf, GLclampf, GLclampf);
  clear_color_fn cc = (clear_color_fn)OSMesaGetProcAddress("glClearColor");
  log_int("glClearColor found", cc != NULL);
  log_int("OSMesaGetDepthBuffer found", OSMesaGetProcAddress("OSMesaGetDepthBuffer") != NULL);
  log_int("OSMesaNoSuchFunction found", OSMesaGetProcAddress("OSMesaNoSuchFunction") != NULL);
  if (cc) cc(0, 0.5f, 0.25f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  return case_finish();
}
