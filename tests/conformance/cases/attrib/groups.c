/* glPushAttrib/glPopAttrib of each group bit: a value of the group is changed after the push
 * and read back after the pop; a value of another group stays changed. */
#include "case.h"

static void show(const char* what, GLenum pname, int n) {
  GLfloat f[4];
  glGetFloatv(pname, f);
  log_floats(what, n, f);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 16, 16);
  glPushAttrib(GL_CURRENT_BIT);
  glColor3f(1, 0, 0);
  glNormal3f(1, 0, 0);
  glPopAttrib();
  show("GL_CURRENT_BIT: colour", GL_CURRENT_COLOR, 4);
  show("GL_CURRENT_BIT: normal", GL_CURRENT_NORMAL, 3);

  glPushAttrib(GL_POINT_BIT);
  glPointSize(4);
  glLineWidth(3); /* GL_LINE_BIT */
  glPopAttrib();
  show("GL_POINT_BIT: point size", GL_POINT_SIZE, 1);
  show("line width (not pushed)", GL_LINE_WIDTH, 1);
  glLineWidth(1);

  glPushAttrib(GL_LINE_BIT);
  glLineStipple(3, 0x0F0F);
  glEnable(GL_LINE_STIPPLE);
  glPopAttrib();
  show("GL_LINE_BIT: stipple repeat", GL_LINE_STIPPLE_REPEAT, 1);
  log_int("GL_LINE_BIT: stipple enabled", glIsEnabled(GL_LINE_STIPPLE));

  glPushAttrib(GL_POLYGON_BIT);
  glCullFace(GL_FRONT);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonOffset(2, 3);
  glEnable(GL_CULL_FACE);
  glPopAttrib();
  show("GL_POLYGON_BIT: cull face is GL_BACK", GL_CULL_FACE_MODE, 1);
  show("GL_POLYGON_BIT: polygon mode", GL_POLYGON_MODE, 2);
  show("GL_POLYGON_BIT: offset factor", GL_POLYGON_OFFSET_FACTOR, 1);
  log_int("GL_POLYGON_BIT: cull enabled", glIsEnabled(GL_CULL_FACE));

  glPushAttrib(GL_LIGHTING_BIT);
  glShadeModel(GL_FLAT);
  const GLfloat amb[4] = {0.5f, 0.5f, 0.5f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  glEnable(GL_LIGHTING);
  glPopAttrib();
  show("GL_LIGHTING_BIT: shade model", GL_SHADE_MODEL, 1);
  show("GL_LIGHTING_BIT: model ambient", GL_LIGHT_MODEL_AMBIENT, 4);
  log_int("GL_LIGHTING_BIT: lighting enabled", glIsEnabled(GL_LIGHTING));

  glPushAttrib(GL_DEPTH_BUFFER_BIT);
  glDepthFunc(GL_GREATER);
  glClearDepth(0.25);
  glDepthMask(GL_FALSE);
  glEnable(GL_DEPTH_TEST);
  glPopAttrib();
  show("GL_DEPTH_BUFFER_BIT: func", GL_DEPTH_FUNC, 1);
  show("GL_DEPTH_BUFFER_BIT: clear", GL_DEPTH_CLEAR_VALUE, 1);
  show("GL_DEPTH_BUFFER_BIT: mask", GL_DEPTH_WRITEMASK, 1);
  log_int("GL_DEPTH_BUFFER_BIT: test", glIsEnabled(GL_DEPTH_TEST));

  glPushAttrib(GL_VIEWPORT_BIT);
  glViewport(1, 2, 3, 4);
  glDepthRange(0.2, 0.3);
  glPopAttrib();
  show("GL_VIEWPORT_BIT: viewport", GL_VIEWPORT, 4);
  show("GL_VIEWPORT_BIT: depth range", GL_DEPTH_RANGE, 2);

  glPushAttrib(GL_TRANSFORM_BIT);
  glMatrixMode(GL_PROJECTION);
  glTranslatef(1, 0, 0); /* matrices are not attributes */
  glEnable(GL_NORMALIZE);
  glEnable(GL_CLIP_PLANE2);
  const GLdouble plane[4] = {1, 2, 3, 4};
  glClipPlane(GL_CLIP_PLANE2, plane);
  glPopAttrib();
  show("GL_TRANSFORM_BIT: matrix mode", GL_MATRIX_MODE, 1);
  log_int("GL_TRANSFORM_BIT: normalize", glIsEnabled(GL_NORMALIZE));
  log_int("GL_TRANSFORM_BIT: clip plane 2", glIsEnabled(GL_CLIP_PLANE2));
  GLdouble eq[4];
  glGetClipPlane(GL_CLIP_PLANE2, eq);
  log_doubles("GL_TRANSFORM_BIT: plane 2", 4, eq);
  GLfloat m[16];
  glGetFloatv(GL_PROJECTION_MATRIX, m);
  log_floats("projection matrix keeps the translation", 16, m);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);

  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glClearColor(1, 0.5f, 0.25f, 1);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glEnable(GL_DITHER);
  glPopAttrib();
  show("GL_COLOR_BUFFER_BIT: clear colour", GL_COLOR_CLEAR_VALUE, 4);
  show("GL_COLOR_BUFFER_BIT: colour mask", GL_COLOR_WRITEMASK, 4);
  log_int("GL_COLOR_BUFFER_BIT: dither", glIsEnabled(GL_DITHER));

  glPushAttrib(GL_HINT_BIT);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glHint(GL_LINE_SMOOTH_HINT, GL_FASTEST);
  glPopAttrib();
  GLint h[2];
  glGetIntegerv(GL_PERSPECTIVE_CORRECTION_HINT, h);
  glGetIntegerv(GL_LINE_SMOOTH_HINT, h + 1);
  log_int("GL_HINT_BIT: hints are GL_DONT_CARE", h[0] == GL_DONT_CARE && h[1] == GL_DONT_CARE);

  glPushAttrib(GL_SCISSOR_BIT);
  glScissor(1, 1, 2, 2);
  glEnable(GL_SCISSOR_TEST);
  glPopAttrib();
  show("GL_SCISSOR_BIT: box", GL_SCISSOR_BOX, 4);
  log_int("GL_SCISSOR_BIT: test", glIsEnabled(GL_SCISSOR_TEST));

  glPushAttrib(GL_LIST_BIT);
  glListBase(7);
  glPopAttrib();
  show("GL_LIST_BIT: list base", GL_LIST_BASE, 1);

  glPushAttrib(GL_POLYGON_STIPPLE_BIT);
  GLubyte pat[128] = {0};
  glPolygonStipple(pat);
  glPopAttrib();
  GLubyte got[128];
  glGetPolygonStipple(got);
  log_bytes("GL_POLYGON_STIPPLE_BIT: first bytes", 4, got);

  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_DITHER);
  glPopAttrib();
  log_int("GL_ENABLE_BIT: offset fill", glIsEnabled(GL_POLYGON_OFFSET_FILL));
  log_int("GL_ENABLE_BIT: dither", glIsEnabled(GL_DITHER));

  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glPointSize(5);
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  glListBase(3);
  glPopAttrib();
  show("GL_ALL_ATTRIB_BITS: point size", GL_POINT_SIZE, 1);
  show("GL_ALL_ATTRIB_BITS: shade model", GL_SHADE_MODEL, 1);
  show("GL_ALL_ATTRIB_BITS: list base", GL_LIST_BASE, 1);
  log_int("GL_ALL_ATTRIB_BITS: depth test", glIsEnabled(GL_DEPTH_TEST));
  log_error("after the groups");
  return case_finish();
}
