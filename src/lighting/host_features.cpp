#include "lighting/reference_math.hpp"

namespace fgl::refmath {

bool hostHasFma() {
  // The FMA kernel variants also use SSE4.1 rounding instructions.
  static const bool has = __builtin_cpu_supports("fma") && __builtin_cpu_supports("sse4.1");
  return has;
}

}  // namespace fgl::refmath
