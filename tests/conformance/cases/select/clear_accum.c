/* glClear and glAccum change no buffer in selection or feedback mode (GL 1.5 5.2, 5.3: no
 * framebuffer contents change outside GL_RENDER); errors are still reported. */
#include "case.h"

static void log_buffers(const char* when) {
  GLubyte rgba[4];
  GLfloat depth;
  GLubyte stencil;
  glReadPixels(5, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  glReadPixels(5, 5, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &stencil);
  log_str("buffers", when);
  log_bytes("colour", 4, rgba);
  log_float("depth", depth);
  log_int("stencil", stencil);
}

static void try_to_change(void) {
  glClearColor(1, 0, 0, 1);
  glClearDepth(0.25);
  glClearStencil(7);
  glClearAccum(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
  glAccum(GL_LOAD, 1.0f);
  glAccum(GL_RETURN, 0.5f);
  glAccum(GL_ADD, 0.5f);
  glClear(0x00100000); /* not a buffer bit */
  log_error("glClear with a bad bit");
  glAccum(GL_RETURN + 100, 1.0f);
  log_error("glAccum with a bad op");
}

int main(int argc, char** argv) {
  case_init_ext(argc, argv, 32, 32, OSMESA_RGBA, GL_UNSIGNED_BYTE, 24, 8, 16);
  glClearColor(0.2f, 0.4f, 0.6f, 1);
  glClearDepth(0.75);
  glClearStencil(3);
  glClearAccum(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
  log_buffers("after the clear");

  GLuint sel[16];
  glSelectBuffer(16, sel);
  glRenderMode(GL_SELECT);
  try_to_change();
  log_int("hits", glRenderMode(GL_RENDER));
  log_buffers("after GL_SELECT");

  GLfloat fb[16];
  glFeedbackBuffer(16, GL_2D, fb);
  glRenderMode(GL_FEEDBACK);
  try_to_change();
  log_int("feedback values", glRenderMode(GL_RENDER));
  log_buffers("after GL_FEEDBACK");

  /* The accumulation buffer still holds its clear value: blue in the left half. */
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 16, 32);
  glAccum(GL_RETURN, 1.0f);
  glDisable(GL_SCISSOR_TEST);
  log_error("after the cases");
  return case_finish();
}
