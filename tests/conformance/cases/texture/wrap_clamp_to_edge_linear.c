/* GL_CLAMP_TO_EDGE on s and t with GL_LINEAR filtering: a 4x4 gradient over texcoords -1.25..2.25,
 * border colour (0.9, 0.2, 0.6, 1) (GL 1.5 3.8.7, 3.8.8). */
#include "tex_util.h"

int main(int argc, char** argv) {
  return tex_wrap_case(argc, argv, GL_CLAMP_TO_EDGE, GL_LINEAR);
}
