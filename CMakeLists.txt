cmake_minimum_required(VERSION 3.25)
project(fixedgl VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FIXEDGL_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FIXEDGL_BUILD_TESTS "Build the unit tests" ON)
option(FIXEDGL_BUILD_CONFORMANCE "Build the conformance suite (needs OSMesa + OpenImageIO)" ON)
option(FIXEDGL_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)

include(cmake/Warnings.cmake)

# Every shared object that forms the drop-in ABI lands in one folder: build/lib.
set(FIXEDGL_LIB_DIR ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${FIXEDGL_LIB_DIR})
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/archive)

find_package(OpenGL REQUIRED COMPONENTS OpenGL)   # only for <GL/gl.h> prototypes/enums
find_package(glm CONFIG QUIET)

add_subdirectory(src)
add_subdirectory(shim)

if(FIXEDGL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(tools)
if(FIXEDGL_BUILD_CONFORMANCE AND EXISTS ${CMAKE_SOURCE_DIR}/conformance/CMakeLists.txt)
  add_subdirectory(conformance)
endif()
if(FIXEDGL_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
