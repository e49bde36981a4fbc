# The drop-in C ABIs, all written to ${FIXEDGL_LIB_DIR} (build/lib):
#   libGL.so.1     gl* entry points
#   libOSMesa.so.8 the OSMesa API + the same gl* entry points
add_library(fixedgl_gl_entry OBJECT gl/gl_entry_points.cpp)
target_link_libraries(fixedgl_gl_entry PRIVATE fixedgl_internal)

add_library(fixedgl_gl SHARED $<TARGET_OBJECTS:fixedgl_gl_entry>)
target_link_libraries(fixedgl_gl PRIVATE fixedgl)
set_target_properties(fixedgl_gl PROPERTIES OUTPUT_NAME GL VERSION 1.0.0 SOVERSION 1
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")

add_library(fixedgl_osmesa SHARED $<TARGET_OBJECTS:fixedgl_gl_entry> osmesa/osmesa.cpp)
target_link_libraries(fixedgl_osmesa PRIVATE fixedgl_internal ${CMAKE_DL_LIBS})
set_target_properties(fixedgl_osmesa PROPERTIES OUTPUT_NAME OSMesa VERSION 8.0.0 SOVERSION 8
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
add_subdirectory(glut)
