// What an unimplemented gl* entry point does: GL_INVALID_OPERATION on the
// current context, and its name on stderr once.
#pragma once

namespace fgl::shim {
void unimplemented(const char* name);
}
