/* The initial state of a new context, per the tables of GL 1.5 chapter 6. */
#include "case.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 24, 16);
  GLfloat f[16];
  GLint i[4];
  glGetFloatv(GL_CURRENT_COLOR, f);
  log_floats("GL_CURRENT_COLOR", 4, f);
  glGetFloatv(GL_CURRENT_NORMAL, f);
  log_floats("GL_CURRENT_NORMAL", 3, f);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
  log_floats("GL_CURRENT_TEXTURE_COORDS", 4, f);
  static const GLenum ints[] = {GL_SHADE_MODEL,
                                GL_MATRIX_MODE,
                                GL_CULL_FACE_MODE,
                                GL_FRONT_FACE,
                                GL_DEPTH_FUNC,
                                GL_LIST_BASE,
                                GL_LINE_STIPPLE_PATTERN,
                                GL_LINE_STIPPLE_REPEAT,
                                GL_COLOR_MATERIAL_FACE,
                                GL_COLOR_MATERIAL_PARAMETER,
                                GL_PERSPECTIVE_CORRECTION_HINT,
                                GL_PACK_ALIGNMENT,
                                GL_UNPACK_ALIGNMENT,
                                GL_MODELVIEW_STACK_DEPTH};
  for (unsigned k = 0; k < sizeof ints / sizeof ints[0]; ++k) {
    glGetIntegerv(ints[k], i);
    log_int("enum", (GLint)ints[k]);
    log_int("  value", i[0]);
  }
  log_error("after the integer queries");
  glGetIntegerv(GL_POLYGON_MODE, i);
  log_ints("GL_POLYGON_MODE", 2, i);
  glGetIntegerv(GL_VIEWPORT, i);
  log_ints("GL_VIEWPORT", 4, i);
  glGetIntegerv(GL_SCISSOR_BOX, i);
  log_ints("GL_SCISSOR_BOX", 4, i);
  glGetFloatv(GL_POINT_SIZE, f);
  glGetFloatv(GL_LINE_WIDTH, f + 1);
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, f + 2);
  log_floats("point size, line width, depth clear", 3, f);
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
  log_floats("GL_LIGHT_MODEL_AMBIENT", 4, f);
  glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f);
  log_floats("GL_LIGHT0 diffuse", 4, f);
  glGetLightfv(GL_LIGHT1, GL_DIFFUSE, f);
  log_floats("GL_LIGHT1 diffuse", 4, f);
  glGetLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, f);
  log_floats("GL_LIGHT3 spot direction", 3, f);
  glGetMaterialfv(GL_FRONT, GL_AMBIENT, f);
  log_floats("material ambient", 4, f);
  log_error("after the vector queries");
  static const GLenum caps[] = {
      GL_DITHER,         GL_DEPTH_TEST,     GL_LIGHTING,     GL_CULL_FACE,
      GL_NORMALIZE,      GL_SCISSOR_TEST,   GL_LINE_STIPPLE, GL_POLYGON_STIPPLE,
      GL_COLOR_MATERIAL, GL_CLIP_PLANE0,    GL_LIGHT0,       GL_POLYGON_OFFSET_FILL,
      GL_VERTEX_ARRAY,   GL_RESCALE_NORMAL, GL_POINT_SMOOTH, GL_BLEND};
  for (unsigned k = 0; k < sizeof caps / sizeof caps[0]; ++k) {
    log_int("glIsEnabled", (GLint)caps[k]);
    log_int("  ", glIsEnabled(caps[k]));
    log_error("  glIsEnabled");
  }
  return case_finish();
}
