/* As rasterpos/texgen_matrix_units, with unit 2's SPHERE_MAP and unit 3's NORMAL_MAP already
 * on for the first raster position, taken while no unit is textured (GL 1.5 2.13: the
 * coordinates still go through texgen, with eye-space normals). */
#define TEXGEN_UNTEXTURED
#include "texgen_matrix_units.c"
