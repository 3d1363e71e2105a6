/* A perspective floor under GL_LINEAR_MIPMAP_LINEAR minification and GL_LINEAR magnification: each
 * mipmap level has its own colours, so the image shows where lambda selects which level
 * (GL 1.5 3.8.8-3.8.9). */
#include "tex_util.h"

int main(int argc, char** argv) {
  return tex_floor_case(argc, argv, GL_LINEAR_MIPMAP_LINEAR);
}
