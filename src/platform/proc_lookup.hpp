#pragma once
// The lookup behind OSMesaGetProcAddress and glXGetProcAddress: a name
// resolves to the function this library exports under it, found in our own
// dynamic symbol table so the answer always matches the export list
// (cmake/softgl_exports.map) and never needs a table of its own.
namespace softgl::platform {

using ExportedProc = void (*)();

// The exported function called `name`, or null.
ExportedProc lookupExportedProc(const char* name);

}  // namespace softgl::platform
