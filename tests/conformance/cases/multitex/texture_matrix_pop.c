/* As multitex/texture_matrix, drawing right after glPopMatrix of the texture stack: the
 * restored matrix applies (GL 1.5 2.10.2). */
#define DRAW_AFTER_POP
#include "texture_matrix.c"
