# The drop-in C ABIs, all written to ${FIXEDGL_LIB_DIR} (build/lib):
#   libGL.so.1     gl* entry points
#   libOSMesa.so.8 the OSMesa API + the same gl* entry points
# GL 1.0-1.3 commands not implemented yet: weak stubs generated from the
# Khronos registry (khronos-api's gl.xml); implemented ones override them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_file(FIXEDGL_GL_XML gl.xml PATHS /usr/share/khronos-api NO_DEFAULT_PATH REQUIRED)
set(FIXEDGL_GL_STUBS ${CMAKE_CURRENT_BINARY_DIR}/gl_stubs.cpp)
add_custom_command(OUTPUT ${FIXEDGL_GL_STUBS}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/gl/gen_gl_stubs.py ${FIXEDGL_GL_XML} ${FIXEDGL_GL_STUBS}
  DEPENDS gl/gen_gl_stubs.py ${FIXEDGL_GL_XML}
  COMMENT "Generating GL 1.x entry-point stubs from gl.xml")

add_library(fixedgl_gl_entry OBJECT gl/gl_entry_points.cpp gl/gl_entry_lists.cpp gl/gl_entry_raster.cpp gl/gl_entry_eval.cpp
  gl/gl_entry_texture.cpp gl/gl_entry_pixels.cpp gl/gl_entry_select.cpp gl/gl_entry_accum.cpp gl/gl_stub_support.cpp ${FIXEDGL_GL_STUBS})
target_include_directories(fixedgl_gl_entry PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gl)
target_link_libraries(fixedgl_gl_entry PRIVATE fixedgl_internal)

# glX* (glXGetProcAddress[ARB] and failing GLX stubs) only in libGL.so.1, as with the reference.
add_library(fixedgl_gl SHARED $<TARGET_OBJECTS:fixedgl_gl_entry> gl/glx_entry_points.cpp)
target_link_libraries(fixedgl_gl PRIVATE fixedgl ${CMAKE_DL_LIBS})
set_target_properties(fixedgl_gl PROPERTIES OUTPUT_NAME GL VERSION 1.0.0 SOVERSION 1
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")

add_library(fixedgl_osmesa SHARED $<TARGET_OBJECTS:fixedgl_gl_entry> osmesa/osmesa.cpp)
target_link_libraries(fixedgl_osmesa PRIVATE fixedgl_internal ${CMAKE_DL_LIBS})
set_target_properties(fixedgl_osmesa PROPERTIES OUTPUT_NAME OSMesa VERSION 8.0.0 SOVERSION 8
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
# Debian's libGLU links libOpenGL.so.0 (glvnd), not libGL.so.1: give it
# fixedgl's GL under that name too, so GLU's gl* calls reach fixedgl.
add_custom_command(TARGET fixedgl_gl POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E create_symlink libGL.so.1 ${FIXEDGL_LIB_DIR}/libOpenGL.so.0
  VERBATIM)

add_subdirectory(glut)

# Install into the private lib/fixedgl folder (cmake/FixedglInstall.cmake, tools/README.md).
include(GNUInstallDirs)
install(TARGETS fixedgl_gl fixedgl_osmesa EXPORT fixedglTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/fixedgl)
