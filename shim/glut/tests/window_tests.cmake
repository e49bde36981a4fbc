# CTest registration of the window back end's tests (label glut). Included from
# tests/programs/CMakeLists.txt, where testing is enabled and the teaching
# programs (prog_smooth, prog_robot_arm) are defined. Each test starts its own
# Xvfb (window_test.sh) and is skipped (exit 77) only when Xvfb is missing.
if(NOT TARGET fixedgl_glut_xtool)
  message(WARNING "shim/glut: no window back end tests (needs GLFW/X11)")
  return()
endif()
set(_win_script ${CMAKE_CURRENT_LIST_DIR}/window_test.sh)
set(_win_out ${CMAKE_CURRENT_BINARY_DIR}/window)
set(_xtool $<TARGET_FILE:fixedgl_glut_xtool>)

add_test(NAME glut_window_screenshot_smooth
  COMMAND bash ${_win_script} screenshot ${_win_out}/smooth ${_xtool} $<TARGET_FILE:prog_smooth> smooth)
set(_win_tests glut_window_screenshot_smooth)
if(TARGET fixedgl_glut_mesa)
  add_test(NAME glut_window_screenshot_smooth_mesa
    COMMAND bash ${_win_script} screenshot ${_win_out}/smooth_mesa ${_xtool} $<TARGET_FILE:prog_smooth> smooth
            ${FIXEDGL_LIB_DIR}/mesa)
  list(APPEND _win_tests glut_window_screenshot_smooth_mesa)
endif()
add_test(NAME glut_window_keys_robot_arm
  COMMAND bash ${_win_script} keys ${_win_out}/robot_arm ${_xtool} $<TARGET_FILE:prog_robot_arm> robot_arm)
add_test(NAME glut_window_input
  COMMAND bash ${_win_script} input ${_win_out}/input ${_xtool} $<TARGET_FILE:glut_window_input>)
list(APPEND _win_tests glut_window_keys_robot_arm glut_window_input)
set_tests_properties(${_win_tests} PROPERTIES LABELS "glut;window" TIMEOUT 120 SKIP_RETURN_CODE 77)

# Window mode without an X server: one line, exit status 2.
add_test(NAME glut_window_rejects_unset_display
  COMMAND ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:prog_hello> -DFRAMES=1 "-DENV=FIXEDGL_GLUT_BACKEND=window;DISPLAY="
          -DEXPECT_RC=2 "-DEXPECT_ERR=DISPLAY is not set" -P ${FIXEDGL_PROGRAMS_DRIVER})
add_test(NAME glut_window_rejects_missing_server
  COMMAND ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:prog_hello> -DFRAMES=1
          "-DENV=FIXEDGL_GLUT_BACKEND=window;DISPLAY=:59321" -DEXPECT_RC=2
          "-DEXPECT_ERR=cannot open the X display ':59321'" -P ${FIXEDGL_PROGRAMS_DRIVER})
set_tests_properties(glut_window_rejects_unset_display glut_window_rejects_missing_server PROPERTIES
  LABELS "glut;window" TIMEOUT 60)
