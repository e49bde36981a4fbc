// glRasterPos: the current raster position, computed the way the reference's
// fixed-function path computes it (on the CPU, not by the vertex pipeline):
// its own transform order, clip tests and a simplified lighting of the front
// face, with libm's powf and sqrtf.
#pragma once

#include "core/derived_state.hpp"
#include "state/gl_state.hpp"

namespace fgl {

// Updates st.current.raster* from the object-space position `obj`.
// `texgenNeedsEye`: an enabled texture's texgen needs eye coordinates (the
// reference then transforms the normal to eye space for lighting and texgen).
void computeRasterPos(GLState& st, Mode mode, const float obj[4], bool texgenNeedsEye);

// glWindowPos: a window position with z mapped by the depth range.
void windowRasterPos(GLState& st, float x, float y, float z);

}  // namespace fgl
