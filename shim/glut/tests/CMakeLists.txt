# Test programs of the GLUT itself. They are registered with CTest in
# tests/programs/CMakeLists.txt (testing is enabled after shim/ is processed).
#
# glut_shapes_test: the shape code linked against a recording fake of the few
# gl* calls it makes; every solid is checked for outward, unit normals that
# agree with the winding.
find_package(GTest REQUIRED)
add_executable(glut_shapes_test shapes_test.cpp fake_gl.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../src/glut_shapes.cpp ${CMAKE_CURRENT_SOURCE_DIR}/../src/glut_teapot.cpp)
target_include_directories(glut_shapes_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(glut_shapes_test PRIVATE GTest::gtest_main)

# glut_api_test: GLUT semantics (callback order, virtual clock, timers, script
# input, menus, queries, font metrics) from a C program built like a student's.
add_executable(glut_api_test api_test.c)
target_link_libraries(glut_api_test PRIVATE fixedgl_gl fixedgl_glut m)
set(FIXEDGL_GLUT_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")

# glut_window_input: logs the callbacks real X events reach (window back end;
# driven by window_test.sh, registered in window_tests.cmake).
add_executable(glut_window_input window_input.c)
target_link_libraries(glut_window_input PRIVATE fixedgl_gl fixedgl_glut)
