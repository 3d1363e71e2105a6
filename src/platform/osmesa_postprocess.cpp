// OSMesaPostprocess: Mesa's gallium post-processing filters (MLAA, colour
// inversion ...) applied at glFinish. softgl has none. Disabling a filter is
// then already true; a request to enable one is refused on stderr, as Mesa
// refuses a filter name it does not know, so a program relying on it is told.
#include <cstdio>

#include "platform/osmesa_context.hpp"

extern "C" GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char* filter,
                                                   unsigned enable_value) {
  if (!osmesa || enable_value == 0) return;
  std::fprintf(stderr, "softgl: OSMesaPostprocess: no post-processing filter \"%s\"; not enabled\n",
               filter ? filter : "(null)");
}
