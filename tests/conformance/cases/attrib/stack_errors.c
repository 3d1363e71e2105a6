/* The attribute stack depth: GL_MAX_ATTRIB_STACK_DEPTH pushes succeed, the next one is
 * GL_STACK_OVERFLOW and changes nothing; a pop of the empty stack is GL_STACK_UNDERFLOW;
 * glPushAttrib inside glBegin/glEnd is GL_INVALID_OPERATION; glPopAttrib in a display list. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  GLint v, max;
  glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max);
  log_int("GL_MAX_ATTRIB_STACK_DEPTH", max);
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &v);
  log_int("GL_ATTRIB_STACK_DEPTH", v);
  glPopAttrib();
  log_error("glPopAttrib on the empty stack");
  for (int i = 0; i < max; ++i) {
    glPointSize((float)(i + 1));
    glPushAttrib(GL_POINT_BIT);
  }
  log_error("GL_MAX_ATTRIB_STACK_DEPTH pushes");
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &v);
  log_int("GL_ATTRIB_STACK_DEPTH when full", v);
  glPointSize(100);
  glPushAttrib(GL_POINT_BIT);
  log_error("one push more");
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &v);
  log_int("GL_ATTRIB_STACK_DEPTH after the overflow", v);
  GLfloat s;
  glPopAttrib();
  glGetFloatv(GL_POINT_SIZE, &s);
  log_float("point size after one pop", s);
  for (int i = 1; i < max; ++i) glPopAttrib();
  glGetFloatv(GL_POINT_SIZE, &s);
  log_float("point size after all pops", s);
  log_error("the pops");
  glBegin(GL_POINTS);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glEnd();
  log_error("glPushAttrib inside glBegin/glEnd");
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &v);
  log_int("GL_ATTRIB_STACK_DEPTH", v);
  GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPushAttrib(GL_POINT_BIT);
  glPointSize(9);
  glPopAttrib();
  glEndList();
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, &v);
  log_int("GL_ATTRIB_STACK_DEPTH after compiling", v);
  glPointSize(2);
  glCallList(list);
  glGetFloatv(GL_POINT_SIZE, &s);
  log_float("point size after the list", s);
  log_error("after the list");
  return case_finish();
}
