/* GL_REFLECTION_MAP texture coordinate generation (GL 1.5 2.11.4) on lit-free spheres, with the
 * texture matrix choosing which generated coordinates reach the 2D texture. */

#include "gen_util.h"

int main(int argc, char** argv) {
  return gen_sphere_case(argc, argv, GL_REFLECTION_MAP);
}
