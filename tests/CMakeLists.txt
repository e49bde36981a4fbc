find_package(GTest REQUIRED)
include(GoogleTest)

# White-box unit tests of the engine's stages.
file(GLOB FIXEDGL_ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/engine_*_test.cpp)
if(FIXEDGL_ENGINE_TESTS)
  add_executable(fixedgl_unit_tests ${FIXEDGL_ENGINE_TESTS})
  target_link_libraries(fixedgl_unit_tests PRIVATE fixedgl_internal GTest::gtest_main)
  gtest_discover_tests(fixedgl_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()

# Tests that compare a stage with the real Mesa: they link the system OSMesa and
# fixedgl's stage sources directly, never fixedgl's own gl* exports.
find_library(SYSTEM_OSMESA NAMES OSMesa PATHS /usr/lib/x86_64-linux-gnu NO_DEFAULT_PATH)
if(SYSTEM_OSMESA)
  add_executable(matrix_test unit/matrix_test.cpp ${PROJECT_SOURCE_DIR}/src/transform/matrix.cpp)
  target_include_directories(matrix_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(matrix_test PRIVATE GTest::gtest_main ${SYSTEM_OSMESA})
  gtest_discover_tests(matrix_test PROPERTIES LABELS "unit;mesa" DISCOVERY_TIMEOUT 60)

  add_executable(line_point_test unit/line_point_test.cpp
    ${PROJECT_SOURCE_DIR}/src/raster/line_setup.cpp ${PROJECT_SOURCE_DIR}/src/raster/point_setup.cpp)
  target_include_directories(line_point_test PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_link_libraries(line_point_test PRIVATE GTest::gtest_main ${SYSTEM_OSMESA})
  gtest_discover_tests(line_point_test PROPERTIES LABELS "unit;mesa" DISCOVERY_TIMEOUT 60)
endif()

# fixedgl against the real Mesa in one process (both libOSMesa dlopen'ed RTLD_LOCAL).
if(SYSTEM_OSMESA)
  add_executable(differential_test differential/differential_test.cpp differential/display_list_test.cpp differential/eval_test.cpp
    differential/point_colour_test.cpp differential/raster_pos_test.cpp differential/logic_op_test.cpp
    differential/polygon_stipple_test.cpp differential/fog_test.cpp
    differential/smooth_prims_test.cpp
    differential/vertex_format_test.cpp
    differential/texture_state_test.cpp differential/texture_render_test.cpp differential/pixels_test.cpp
    differential/select_feedback_test.cpp differential/accum_test.cpp
    differential/gl_api.cpp)
  target_compile_definitions(differential_test PRIVATE
    FIXEDGL_OSMESA_PATH="$<TARGET_FILE:fixedgl_osmesa>"
    MESA_OSMESA_PATH="/usr/lib/x86_64-linux-gnu/libOSMesa.so.8")
  target_link_libraries(differential_test PRIVATE GTest::gtest_main ${CMAKE_DL_LIBS})
  add_dependencies(differential_test fixedgl_osmesa)
  # Under ASan, leak checking is off for the processes that load Mesa's llvmpipe: LeakSanitizer's
  # stop-the-world tracer has crashed at exit among llvmpipe's worker threads ("Tracer caught
  # signal 11"); fixedgl's own leaks are checked by every fixedgl-only test.
  # (One value per property: gtest_discover_tests splits list values. The tests
  # select llvmpipe themselves with setenv.)
  set(FIXEDGL_MESA_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  gtest_discover_tests(differential_test PROPERTIES LABELS unit ENVIRONMENT "${FIXEDGL_MESA_TEST_ENV}" DISCOVERY_TIMEOUT 60)

  # GL errors and queryable state after each call, fixedgl against Mesa.
  add_executable(state_test differential/state_test.cpp differential/gl_api.cpp)
  target_compile_definitions(state_test PRIVATE
    FIXEDGL_OSMESA_PATH="$<TARGET_FILE:fixedgl_osmesa>"
    MESA_OSMESA_PATH="/usr/lib/x86_64-linux-gnu/libOSMesa.so.8")
  target_link_libraries(state_test PRIVATE GTest::gtest_main ${CMAKE_DL_LIBS})
  add_dependencies(state_test fixedgl_osmesa)
  gtest_discover_tests(state_test PROPERTIES LABELS unit ENVIRONMENT "${FIXEDGL_MESA_TEST_ENV}" DISCOVERY_TIMEOUT 60)
endif()

# A user's OSMesa program, unchanged, linked with -lOSMesa against the system
# library and against build/lib: the two must render identical bytes.
if(SYSTEM_OSMESA)
  add_executable(osmesa_program_mesa osmesa_program/lit_scenes.c)
  target_link_libraries(osmesa_program_mesa PRIVATE ${SYSTEM_OSMESA} m)
  add_executable(osmesa_program_fixedgl osmesa_program/lit_scenes.c)
  target_link_libraries(osmesa_program_fixedgl PRIVATE fixedgl_osmesa m)
  foreach(scene 0 1 2 3)
    add_test(NAME osmesa_program.scene${scene}
      COMMAND ${CMAKE_COMMAND} -DMESA_PROGRAM=$<TARGET_FILE:osmesa_program_mesa>
              -DFIXEDGL_PROGRAM=$<TARGET_FILE:osmesa_program_fixedgl> -DSCENE=${scene}
              -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/osmesa_program/compare.cmake)
    set_tests_properties(osmesa_program.scene${scene} PROPERTIES LABELS "unit;mesa" ENVIRONMENT "GALLIUM_DRIVER=llvmpipe")
  endforeach()
endif()
add_subdirectory(programs)
# Debian's libGLU and the glX/extension surface on fixedgl's libGL, against Mesa.
add_subdirectory(glu)

# Reliability: determinism of rendered bytes and a replay of the fuzz seed corpus.
add_subdirectory(fuzz)
# Shim robustness: gl* without a context, exit() inside glBegin, destroyed contexts, threads.
add_subdirectory(robustness)
