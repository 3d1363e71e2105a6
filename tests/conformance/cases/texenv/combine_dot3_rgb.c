/* GL_COMBINE with GL_DOT3_RGB (GL 1.5 3.8.13, table 3.23): texture, primary and constant
 * colour as arguments under each operand, RGB/ALPHA scale 1, 2 and 4. */

#include "env_util.h"

int main(int argc, char** argv) {
  return env_combine_case(argc, argv, GL_DOT3_RGB);
}
