/* The raster position's state after glRasterPos through modelview and projection matrices and a
 * viewport and depth range: GL_CURRENT_RASTER_POSITION, _DISTANCE, _COLOR, _SECONDARY_COLOR,
 * _INDEX, _TEXTURE_COORDS, _POSITION_VALID; initial values; push/pop with GL_CURRENT_BIT. */
#include "case.h"

static void dump(const char* what) {
  GLfloat v[4];
  GLint valid;
  log_str("state", what);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
  log_floats("  position", 4, v);
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
  log_floats("  distance", 1, v);
  glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
  log_floats("  colour", 4, v);
  glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, v);
  log_floats("  secondary", 4, v);
  glGetFloatv(GL_CURRENT_RASTER_INDEX, v);
  log_floats("  index", 1, v);
  glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
  log_floats("  texcoords", 4, v);
  glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  log_int("  valid", valid);
}

int main(int argc, char** argv) {
  case_init(argc, argv, 32, 32);
  dump("initial");
  glViewport(4, 2, 20, 24);
  glDepthRange(0.2, 0.6);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.5f, -0.25f, -3);
  glRotatef(30, 0, 1, 0);
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glIndexf(5);
  glTexCoord4f(0.5f, 0.25f, -1, 2);
  glRasterPos3f(0.2f, 0.3f, 0.4f);
  dump("perspective");
  glPushAttrib(GL_CURRENT_BIT);
  glColor3f(1, 0, 0);
  glRasterPos2f(0, 0);
  dump("second position");
  glPopAttrib();
  dump("after glPopAttrib");
  glRasterPos4f(0.4f, 0.4f, 0.4f, 2);
  dump("w = 2");
  return case_finish();
}
