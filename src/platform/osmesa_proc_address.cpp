// OSMesaGetProcAddress: the GL and OSMesa functions this library exports
// (platform/proc_lookup.hpp).
#include <cstring>

#include "platform/osmesa_context.hpp"
#include "platform/proc_lookup.hpp"

extern "C" GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* funcName) {
  if (!funcName) return nullptr;
  if (std::strncmp(funcName, "gl", 2) != 0 && std::strncmp(funcName, "OSMesa", 6) != 0)
    return nullptr;
  return softgl::platform::lookupExportedProc(funcName);
}
