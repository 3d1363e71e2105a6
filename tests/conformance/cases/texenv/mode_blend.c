/* GL_BLEND on every base format (GL 1.5 3.8.13, table 3.22): ALPHA, LUMINANCE,
 * LUMINANCE_ALPHA, INTENSITY, RGB, RGBA in columns, three primary colours in rows. */

#include "env_util.h"

int main(int argc, char** argv) {
  return env_mode_case(argc, argv, GL_BLEND);
}
