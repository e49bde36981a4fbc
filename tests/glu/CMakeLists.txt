# Debian's libGLU.so.1 on fixedgl's libGL.so.1 against the same libGLU on Mesa,
# and libGL.so.1's drop-in surface (glX*, GL_EXTENSIONS), in one process: fixedgl
# in the global scope, Mesa in a link-map namespace of its own (glu_side.hpp);
# the tests link neither GL nor GLU themselves.
find_library(FIXEDGL_GLU_LIBRARY NAMES GLU)
if(NOT SYSTEM_OSMESA OR NOT FIXEDGL_GLU_LIBRARY)
  message(WARNING "tests/glu: needs the system OSMesa and libGLU (Debian: libosmesa6-dev libglu1-mesa-dev); disabled")
  return()
endif()

foreach(t glu_test gl_dropin_test)
  add_executable(${t} ${t}.cpp glu_side.cpp ${PROJECT_SOURCE_DIR}/tests/differential/gl_api.cpp)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/differential)
  target_compile_definitions(${t} PRIVATE
    FIXEDGL_GL_PATH="$<TARGET_FILE:fixedgl_gl>"
    FIXEDGL_OSMESA_PATH="$<TARGET_FILE:fixedgl_osmesa>"
    MESA_OSMESA_PATH="/usr/lib/x86_64-linux-gnu/libOSMesa.so.8"
    FIXEDGL_GL_STUBS_SOURCE="${PROJECT_BINARY_DIR}/shim/gl_stubs.cpp")
  target_link_libraries(${t} PRIVATE GTest::gtest_main ${CMAKE_DL_LIBS})
  add_dependencies(${t} fixedgl_gl fixedgl_osmesa)
  gtest_discover_tests(${t} PROPERTIES LABELS "unit;glu;mesa" ENVIRONMENT "GALLIUM_DRIVER=llvmpipe"
    DISCOVERY_TIMEOUT 60)
endforeach()
