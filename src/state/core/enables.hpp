#pragma once
// The glEnable/glDisable capability table (GL 1.5 §2.x-4.x, table 6.x "enable"
// columns). One table serves glEnable, glDisable, glIsEnabled and
// glPush/PopAttrib(GL_ENABLE_BIT), so they can never disagree.
//
// Capabilities that are accepted but only stored for now (their stage is not
// rasterized yet): GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_POLYGON_SMOOTH;
// GL_INDEX_LOGIC_OP is state only (RGBA contexts); GL_DITHER is the identity.
// Capabilities of other areas not in the table yet are GL_INVALID_ENUM.
#include <cstdint>
#include <optional>
#include <span>

#include "state/core/context.hpp"

namespace softgl::state {

struct EnableSlot {
  bool* flag = nullptr;  // the state variable the capability toggles
  uint32_t dirty = 0;    // what validate() must rebuild when it changes
};

// The slot of `cap`, or nullopt if glEnable does not accept it (the caller
// raises GL_INVALID_ENUM). Client-state arrays are not here (glEnableClientState).
std::optional<EnableSlot> enableSlot(Context& ctx, GLenum cap);

// glIsEnabled's answer for the server-side capabilities; nullopt if unknown.
std::optional<bool> isEnabled(Context& ctx, GLenum cap);

// Every capability in the table, for GL_ENABLE_BIT.
std::span<const GLenum> enableCapabilities();

// glEnable / glDisable with their errors (INVALID_ENUM, INVALID_OPERATION
// inside Begin/End).
void setEnabled(Context& ctx, GLenum cap, bool value);

}  // namespace softgl::state
