# User-facing tools (fixedgl-run, fixedgl-compare), and the package half of the
# install (cmake/FixedglInstall.cmake: symlinks, header, CMake package,
# pkg-config). See tools/README.md.
include(GNUInstallDirs)

# fixedgl's drop-in libraries install into a private folder (lib/fixedgl), so
# they never shadow the system libGL for other programs; the tools find them
# relative to their own location, in an install and in the build tree.
# The libraries' install(TARGETS) in src/, shim/, shim/glut/ use the same folder.
set(FIXEDGL_INSTALL_PRIVATE_LIBDIR ${CMAKE_INSTALL_LIBDIR}/fixedgl)
file(RELATIVE_PATH FIXEDGL_TOOLS_BIN_TO_LIB /fixedgl-prefix/${CMAKE_INSTALL_BINDIR}
  /fixedgl-prefix/${FIXEDGL_INSTALL_PRIVATE_LIBDIR})

add_library(fixedgl_tools_common STATIC src/common.cpp)
target_compile_definitions(fixedgl_tools_common PRIVATE FIXEDGL_TOOLS_INSTALL_LIBDIR="${FIXEDGL_TOOLS_BIN_TO_LIB}")
target_include_directories(fixedgl_tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)

add_executable(fixedgl-run src/fixedgl_run.cpp)
target_link_libraries(fixedgl-run PRIVATE fixedgl_tools_common)
set(FIXEDGL_TOOLS fixedgl-run)

# OpenImageIO is located by hand: Debian 12's OpenImageIOConfig.cmake references
# /usr/include/opencv4, which fails generation without libopencv-dev.
find_path(FIXEDGL_TOOLS_OIIO_INCLUDE OpenImageIO/imageio.h)
find_library(FIXEDGL_TOOLS_OIIO_LIB OpenImageIO)
find_library(FIXEDGL_TOOLS_OIIO_UTIL_LIB OpenImageIO_Util)
if(FIXEDGL_TOOLS_OIIO_INCLUDE AND FIXEDGL_TOOLS_OIIO_LIB AND FIXEDGL_TOOLS_OIIO_UTIL_LIB)
  # The frame comparison is a library of its own so its test can call it on crafted images.
  add_library(fixedgl_tools_compare STATIC src/frame_compare.cpp)
  target_include_directories(fixedgl_tools_compare SYSTEM PUBLIC ${FIXEDGL_TOOLS_OIIO_INCLUDE})
  target_include_directories(fixedgl_tools_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(fixedgl_tools_compare PUBLIC ${FIXEDGL_TOOLS_OIIO_LIB} ${FIXEDGL_TOOLS_OIIO_UTIL_LIB})
  add_executable(fixedgl-compare src/fixedgl_compare.cpp)
  target_link_libraries(fixedgl-compare PRIVATE fixedgl_tools_common fixedgl_tools_compare)
  list(APPEND FIXEDGL_TOOLS fixedgl-compare)
else()
  message(WARNING "tools: OpenImageIO (libopenimageio-dev) not found: no fixedgl-compare")
endif()
install(TARGETS ${FIXEDGL_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

include(${PROJECT_SOURCE_DIR}/cmake/FixedglInstall.cmake)

if(FIXEDGL_BUILD_TESTS)
  add_subdirectory(tests)
endif()
