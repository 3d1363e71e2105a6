/* Name stack and render mode errors: glLoadName on an empty stack, glPopName underflow,
 * glPushName overflow at GL_MAX_NAME_STACK_DEPTH, name commands outside GL_SELECT, glSelectBuffer
 * in selection mode, glRenderMode with a bad mode and inside glBegin/glEnd. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLint v;
  glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &v);
  log_int("GL_MAX_NAME_STACK_DEPTH", v);
  glGetIntegerv(GL_RENDER_MODE, &v);
  log_int("GL_RENDER_MODE is GL_RENDER", v == GL_RENDER);
  glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &v);
  log_int("GL_SELECTION_BUFFER_SIZE initially", v);
  /* Outside selection mode the name commands are ignored. */
  glPushName(3);
  glPopName();
  glPopName();
  glLoadName(1);
  log_error("name commands in GL_RENDER");
  glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
  log_int("GL_NAME_STACK_DEPTH in GL_RENDER", v);

  GLuint buf[32];
  glSelectBuffer(-1, buf);
  log_error("glSelectBuffer(-1)");
  glSelectBuffer(32, buf);
  glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &v);
  log_int("GL_SELECTION_BUFFER_SIZE", v);
  void* p = 0;
  glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
  log_int("GL_SELECTION_BUFFER_POINTER is the buffer", p == (void*)buf);
  glRenderMode(GL_SELECT);
  glSelectBuffer(32, buf);
  log_error("glSelectBuffer in GL_SELECT");
  glLoadName(1);
  log_error("glLoadName on an empty stack");
  glPopName();
  log_error("glPopName on an empty stack");
  for (int i = 0; i < 64; ++i) glPushName((GLuint)i);
  log_error("64 glPushName");
  glPushName(64);
  log_error("65th glPushName");
  glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
  log_int("GL_NAME_STACK_DEPTH", v);
  glInitNames();
  glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
  log_int("GL_NAME_STACK_DEPTH after glInitNames", v);
  glBegin(GL_POINTS);
  glPushName(1);
  glEnd();
  log_error("glPushName inside glBegin/glEnd");
  glBegin(GL_POINTS);
  log_int("glRenderMode inside glBegin/glEnd returns", glRenderMode(GL_RENDER));
  glEnd();
  log_error("glRenderMode inside glBegin/glEnd");
  log_int("glRenderMode(GL_POINT) returns", glRenderMode(GL_POINT));
  log_error("glRenderMode(GL_POINT)");
  glGetIntegerv(GL_RENDER_MODE, &v);
  log_int("GL_RENDER_MODE still GL_SELECT", v == GL_SELECT);
  log_int("glRenderMode(GL_RENDER) returns", glRenderMode(GL_RENDER));
  log_error("after leaving GL_SELECT");
  return case_finish();
}
