/* As feedback/texgen_matrix, with unit 0 not textured: GL 1.5 5.3 still reports its
 * coordinates after texgen and the texture matrix (2.11.4 and 2.10.2 apply to every unit). */
#define UNIT0_UNTEXTURED
#include "texgen_matrix.c"
