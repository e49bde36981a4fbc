# Project-wide compile policy.
#  * warnings are errors;
#  * -ffp-contract=off: the reference (Mesa's C code and llvmpipe's JIT) rounds every
#    multiply and add separately except where it calls fma explicitly, and fixedgl
#    calls std::fma at exactly those places. Letting the compiler fuse would change bits.
#  * no -ffast-math, ever (NaN/Inf behaviour is part of the contract);
#    -fno-math-errno only drops errno updates, so sqrtf and friends inline.
add_compile_options(-Wall -Wextra -Wpedantic -Werror -ffp-contract=off -fno-fast-math -fno-math-errno)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_compile_options(-Wno-gnu-zero-variadic-macro-arguments)
endif()
if(FIXEDGL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
