# fixedgl's GLUT: a freeglut-compatible libglut.so.3 with a headless back end.
#
# The GLUT core (src/*.cpp) talks to the GL only through the OSMesa API and
# gl* calls, so one set of objects is linked twice:
#   build/lib/libglut.so.3        over fixedgl's libOSMesa.so.8 (fixedgl_osmesa)
#   build/lib/mesa/libglut.so.3   over the system (real Mesa) libOSMesa.so.8
# build/lib/mesa also gets libGL.so.1 and libOpenGL.so.0 stubs that pull in the
# system libOSMesa, so LD_LIBRARY_PATH=build/lib/mesa runs a program entirely on
# Mesa with the same GLUT code (shapes, fonts). See README.md.
find_package(ZLIB REQUIRED)

# The window back end (FIXEDGL_GLUT_BACKEND=window): GLFW with no client API,
# frames put with Xlib. Only libglut links GLFW and X11; without them the GLUT
# builds with a stub that refuses window mode with a message (exit 2).
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(FIXEDGL_GLUT_GLFW IMPORTED_TARGET glfw3 x11)
  pkg_check_modules(FIXEDGL_GLUT_X11 IMPORTED_TARGET x11)
endif()
if(FIXEDGL_GLUT_GLFW_FOUND)
  set(FIXEDGL_GLUT_WINDOW_SRC src/glut_window_backend_glfw.cpp)
else()
  message(WARNING "shim/glut: glfw3/x11 not found (Debian: libglfw3-dev libx11-dev libxrandr-dev): "
                  "no window back end")
  set(FIXEDGL_GLUT_WINDOW_SRC src/glut_window_backend_none.cpp)
endif()

add_library(fixedgl_glut_core OBJECT
  src/glut_callbacks.cpp
  src/glut_fonts.cpp
  src/glut_headless.cpp
  src/glut_init.cpp
  src/glut_loop.cpp
  src/glut_menu.cpp
  src/glut_misc.cpp
  src/glut_shapes.cpp
  src/glut_teapot.cpp
  src/glut_window.cpp
  ${FIXEDGL_GLUT_WINDOW_SRC})
target_include_directories(fixedgl_glut_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fixedgl_glut_core PRIVATE ZLIB::ZLIB)
set(FIXEDGL_GLUT_WINDOW_LIBS "")
if(FIXEDGL_GLUT_GLFW_FOUND)
  # SYSTEM: GLFW's and Xlib's headers are not held to this project's warnings.
  target_include_directories(fixedgl_glut_core SYSTEM PRIVATE ${FIXEDGL_GLUT_GLFW_INCLUDE_DIRS})
  set(FIXEDGL_GLUT_WINDOW_LIBS PkgConfig::FIXEDGL_GLUT_GLFW)
endif()

set(FIXEDGL_GLUT_MAP ${CMAKE_CURRENT_SOURCE_DIR}/src/libglut.map)

add_library(fixedgl_glut SHARED $<TARGET_OBJECTS:fixedgl_glut_core>)
target_link_libraries(fixedgl_glut PRIVATE fixedgl_osmesa ZLIB::ZLIB ${FIXEDGL_GLUT_WINDOW_LIBS} ${CMAKE_DL_LIBS})
target_link_options(fixedgl_glut PRIVATE "LINKER:--version-script=${FIXEDGL_GLUT_MAP}")
set_target_properties(fixedgl_glut PROPERTIES OUTPUT_NAME glut VERSION 3.12.0 SOVERSION 3
  LINK_DEPENDS ${FIXEDGL_GLUT_MAP} BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
# Debian 12's freeglut has the SONAME libglut.so.3.12 (older systems: libglut.so.3).
# Binaries built against the system GLUT need that file name: a symlink answers it.
add_custom_command(TARGET fixedgl_glut POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE_NAME:fixedgl_glut> $<TARGET_FILE_DIR:fixedgl_glut>/libglut.so.3.12
  VERBATIM)

# The same GLUT over the real Mesa OSMesa. DT_RPATH (not RUNPATH) to the system
# folder keeps libOSMesa.so.8 the system one even when LD_LIBRARY_PATH names build/lib.
find_library(FIXEDGL_SYSTEM_OSMESA NAMES libOSMesa.so.8 OSMesa PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(FIXEDGL_SYSTEM_OSMESA)
  get_filename_component(FIXEDGL_SYSTEM_LIBDIR ${FIXEDGL_SYSTEM_OSMESA} DIRECTORY)
  set(FIXEDGL_MESA_LIB_DIR ${FIXEDGL_LIB_DIR}/mesa)

  add_library(fixedgl_glut_mesa SHARED $<TARGET_OBJECTS:fixedgl_glut_core>)
  target_link_libraries(fixedgl_glut_mesa PRIVATE ${FIXEDGL_SYSTEM_OSMESA} ZLIB::ZLIB ${FIXEDGL_GLUT_WINDOW_LIBS}
    ${CMAKE_DL_LIBS})
  target_link_options(fixedgl_glut_mesa PRIVATE "LINKER:--version-script=${FIXEDGL_GLUT_MAP}"
    "LINKER:--disable-new-dtags")
  set_target_properties(fixedgl_glut_mesa PROPERTIES OUTPUT_NAME glut VERSION 3.12.0 SOVERSION 3
    LIBRARY_OUTPUT_DIRECTORY ${FIXEDGL_MESA_LIB_DIR} LINK_DEPENDS ${FIXEDGL_GLUT_MAP}
    BUILD_RPATH ${FIXEDGL_SYSTEM_LIBDIR} INSTALL_RPATH ${FIXEDGL_SYSTEM_LIBDIR})
  add_custom_command(TARGET fixedgl_glut_mesa POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE_NAME:fixedgl_glut_mesa> $<TARGET_FILE_DIR:fixedgl_glut_mesa>/libglut.so.3.12
    VERBATIM)

  foreach(stub IN ITEMS GL OpenGL)
    add_library(fixedgl_mesa_${stub} SHARED src/mesa_gl_stub.c)
    target_link_libraries(fixedgl_mesa_${stub} PRIVATE ${FIXEDGL_SYSTEM_OSMESA})
    target_link_options(fixedgl_mesa_${stub} PRIVATE "LINKER:--no-as-needed" "LINKER:--disable-new-dtags")
    set_target_properties(fixedgl_mesa_${stub} PROPERTIES OUTPUT_NAME ${stub}
      LIBRARY_OUTPUT_DIRECTORY ${FIXEDGL_MESA_LIB_DIR} C_VISIBILITY_PRESET hidden
      BUILD_RPATH ${FIXEDGL_SYSTEM_LIBDIR} INSTALL_RPATH ${FIXEDGL_SYSTEM_LIBDIR})
  endforeach()
  set_target_properties(fixedgl_mesa_GL PROPERTIES VERSION 1.7.0 SOVERSION 1)
  set_target_properties(fixedgl_mesa_OpenGL PROPERTIES VERSION 0.0.0 SOVERSION 0)
  add_custom_target(fixedgl_glut_mesa_all ALL DEPENDS fixedgl_glut_mesa fixedgl_mesa_GL fixedgl_mesa_OpenGL)
endif()

# Tools: frame checks and pixel comparison of two frame folders.
# OpenImageIO is located by hand: Debian 12's OpenImageIOConfig.cmake references
# /usr/include/opencv4, which fails generation without libopencv-dev.
find_path(FIXEDGL_GLUT_OIIO_INCLUDE OpenImageIO/imageio.h)
find_library(FIXEDGL_GLUT_OIIO_LIB OpenImageIO)
find_library(FIXEDGL_GLUT_OIIO_UTIL_LIB OpenImageIO_Util)
if(FIXEDGL_GLUT_OIIO_INCLUDE AND FIXEDGL_GLUT_OIIO_LIB AND FIXEDGL_GLUT_OIIO_UTIL_LIB)
  add_executable(fixedgl_glut_frames tools/glut_frames.cpp)
  target_include_directories(fixedgl_glut_frames SYSTEM PRIVATE ${FIXEDGL_GLUT_OIIO_INCLUDE})
  target_link_libraries(fixedgl_glut_frames PRIVATE ${FIXEDGL_GLUT_OIIO_LIB} ${FIXEDGL_GLUT_OIIO_UTIL_LIB})
else()
  message(WARNING "shim/glut: OpenImageIO (libopenimageio-dev) not found: no frame check/compare tool")
endif()

# The window back end's test driver: finds, drives and photographs X windows.
if(FIXEDGL_GLUT_GLFW_FOUND)
  add_executable(fixedgl_glut_xtool tools/glut_xtool.cpp)
  target_link_libraries(fixedgl_glut_xtool PRIVATE PkgConfig::FIXEDGL_GLUT_X11 ZLIB::ZLIB)
endif()

if(FIXEDGL_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Install into the private lib/fixedgl folder, the Mesa side into lib/fixedgl/mesa
# (cmake/FixedglInstall.cmake, tools/README.md).
include(GNUInstallDirs)
install(TARGETS fixedgl_glut EXPORT fixedglTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/fixedgl)
if(TARGET fixedgl_glut_mesa)
  install(TARGETS fixedgl_glut_mesa fixedgl_mesa_GL fixedgl_mesa_OpenGL
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/fixedgl/mesa NAMELINK_SKIP)
endif()
