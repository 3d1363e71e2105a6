/* glPushClientAttrib/glPopClientAttrib: GL_CLIENT_PIXEL_STORE_BIT, GL_CLIENT_VERTEX_ARRAY_BIT,
 * GL_CLIENT_ALL_ATTRIB_BITS; the stack depth, overflow and underflow. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLint v, max;
  glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &max);
  log_int("GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", max);
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &v);
  log_int("GL_CLIENT_ATTRIB_STACK_DEPTH", v);

  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &v);
  log_int("GL_CLIENT_ATTRIB_STACK_DEPTH after a push", v);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 7);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  static GLfloat verts[8];
  glVertexPointer(2, GL_FLOAT, 8, verts); /* not pushed */
  glEnableClientState(GL_VERTEX_ARRAY);
  glPopClientAttrib();
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &v);
  log_int("GL_UNPACK_ALIGNMENT", v);
  glGetIntegerv(GL_PACK_ROW_LENGTH, &v);
  log_int("GL_PACK_ROW_LENGTH", v);
  glGetIntegerv(GL_UNPACK_SWAP_BYTES, &v);
  log_int("GL_UNPACK_SWAP_BYTES", v);
  log_int("vertex array still enabled", glIsEnabled(GL_VERTEX_ARRAY));
  glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &v);
  log_int("vertex array stride still 8", v);

  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  glDisableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  static GLubyte colors[16];
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  glVertexPointer(3, GL_FLOAT, 0, verts + 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 2); /* not pushed */
  glPopClientAttrib();
  log_int("vertex array enabled again", glIsEnabled(GL_VERTEX_ARRAY));
  log_int("colour array disabled again", glIsEnabled(GL_COLOR_ARRAY));
  glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
  log_int("GL_VERTEX_ARRAY_SIZE", v);
  void* p;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  log_int("vertex pointer restored", p == (void*)verts);
  glGetIntegerv(GL_PACK_ALIGNMENT, &v);
  log_int("GL_PACK_ALIGNMENT stays 2", v);

  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopClientAttrib();
  glGetIntegerv(GL_PACK_ALIGNMENT, &v);
  log_int("GL_CLIENT_ALL_ATTRIB_BITS: GL_PACK_ALIGNMENT", v);
  log_int("GL_CLIENT_ALL_ATTRIB_BITS: vertex array", glIsEnabled(GL_VERTEX_ARRAY));

  glPopClientAttrib();
  log_error("glPopClientAttrib on the empty stack");
  for (int i = 0; i < max; ++i) glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  log_error("GL_MAX_CLIENT_ATTRIB_STACK_DEPTH pushes");
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  log_error("one push more");
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &v);
  log_int("GL_CLIENT_ATTRIB_STACK_DEPTH when full", v);
  for (int i = 0; i < max; ++i) glPopClientAttrib();
  log_error("the pops");
  /* The server stack is another stack. */
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &v);
  log_int("GL_CLIENT_ATTRIB_STACK_DEPTH after glPushAttrib", v);
  glPopAttrib();
  log_error("after the client stack");
  return case_finish();
}
