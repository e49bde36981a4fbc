# The libFuzzer build of fuzz_gl_calls: a project of its own, configured with
# clang (tests/fuzz/run.sh does it). It builds fixedgl itself from the source
# tree with AddressSanitizer + UndefinedBehaviorSanitizer (FIXEDGL_SANITIZE,
# UB aborts) and libFuzzer's coverage instrumentation, then links the fuzzer
# against fixedgl's libGL (target fixedgl_gl) so every call goes through the
# gl* C entry points and their argument conversions.
#
#   cmake -S tests/fuzz/libfuzzer -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build-fuzz --target fuzz_gl_calls
cmake_minimum_required(VERSION 3.25)
project(fixedgl_fuzz LANGUAGES C CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz_gl_calls needs clang's libFuzzer: configure with "
                      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ (Debian: clang libclang-rt-14-dev)")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

get_filename_component(FIXEDGL_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)

# fixedgl with its own sanitizer switch, and nothing but the libraries.
set(FIXEDGL_SANITIZE ON)
set(FIXEDGL_BUILD_TESTS OFF)
set(FIXEDGL_BUILD_CONFORMANCE OFF)
set(FIXEDGL_BUILD_BENCH OFF)
# Coverage feedback from every object of the libraries, not only the fuzzer's.
string(APPEND CMAKE_C_FLAGS " -fsanitize=fuzzer-no-link")
string(APPEND CMAKE_CXX_FLAGS " -fsanitize=fuzzer-no-link")
# libstdc++'s AddressSanitizer annotations: an access past a std::vector's size
# is reported even inside its capacity (the engine keeps its buffers in vectors).
add_compile_definitions(_GLIBCXX_SANITIZE_VECTOR)
add_subdirectory(${FIXEDGL_ROOT} fixedgl)

# The project's compile policy (warnings are errors, sanitizers) for the fuzzer too.
include(${FIXEDGL_ROOT}/cmake/Warnings.cmake)
add_executable(fuzz_gl_calls ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_gl_calls.cpp)
set_target_properties(fuzz_gl_calls PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_compile_options(fuzz_gl_calls PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_gl_calls PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_gl_calls PRIVATE fixedgl_gl fixedgl_internal)
