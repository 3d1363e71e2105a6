/* gluBuild2DMipmaps with GL_FLOAT (GLU 1.3 3.2): libGLU averages floats in float; levels of a
 * power-of-two and a rescaled RGBA image read back as RGBA8. */
#include <GL/glu.h>

#include "mip_util.h"

int main(int argc, char** argv) {
  case_init(argc, argv, 8, 8);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  mip_build_2d("FLOAT 4x4", GL_RGBA, 4, 4, GL_RGBA, GL_FLOAT, 16 * 16, 30);
  mip_build_2d("FLOAT 5x3", GL_RGBA, 5, 3, GL_RGBA, GL_FLOAT, 15 * 16, 31);
  return case_finish();
}
