# Tests of fixedgl-run, fixedgl-compare and the install (label "tools").
#
# The programs are built as a student builds them on any Debian machine,
# `cc prog.c -lGL -lGLU -lglut -lm` against the *system* libraries (no rpath to
# fixedgl): only the tools make them run on fixedgl or on Mesa.
find_library(FIXEDGL_TOOLS_SYSTEM_GL NAMES GL)
find_library(FIXEDGL_TOOLS_SYSTEM_GLU NAMES GLU)
find_library(FIXEDGL_TOOLS_SYSTEM_GLUT NAMES glut)
if(NOT FIXEDGL_TOOLS_SYSTEM_GL OR NOT FIXEDGL_TOOLS_SYSTEM_GLU OR NOT FIXEDGL_TOOLS_SYSTEM_GLUT)
  message(WARNING "tools/tests: system libGL/libGLU/libglut not found (Debian: libgl-dev libglu1-mesa-dev "
                  "libglut-dev); tool tests disabled")
  return()
endif()

set(_driver ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(_run $<TARGET_FILE:fixedgl-run>)

function(student_program name source)
  add_executable(tools_student_${name} ${source})
  set_target_properties(tools_student_${name} PROPERTIES OUTPUT_NAME ${name}
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(tools_student_${name} PRIVATE ${FIXEDGL_TOOLS_SYSTEM_GL} ${FIXEDGL_TOOLS_SYSTEM_GLU}
    ${FIXEDGL_TOOLS_SYSTEM_GLUT} m)
endfunction()
foreach(p hello smooth lit_sphere spin_cube)
  student_program(${p} ${PROJECT_SOURCE_DIR}/tests/programs/${p}.c)
endforeach()
student_program(crash ${CMAKE_CURRENT_SOURCE_DIR}/crash.c)
student_program(spec_deviation ${CMAKE_CURRENT_SOURCE_DIR}/spec_deviation.c)
set(_student ${CMAKE_CURRENT_BINARY_DIR})

# tool_test(NAME CMD a|b|c [RC n] [EXPECT r1|r2] [REJECT r] [extra -D settings...])
function(tool_test name)
  cmake_parse_arguments(T "" "CMD;RC;EXPECT;REJECT" "DEFS" ${ARGN})
  if(NOT DEFINED T_RC)
    set(T_RC 0)
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${T_CMD}" -DEXPECT_RC=${T_RC} "-DEXPECT=${T_EXPECT}"
    "-DREJECT=${T_REJECT}" ${T_DEFS} -P ${_driver})
  set_tests_properties(${name} PROPERTIES LABELS tools TIMEOUT 120)
endfunction()

# ---- fixedgl-run
tool_test(tools_run_help CMD "${_run}|--help" EXPECT
  "usage: fixedgl-run|--headless|--window|--frames N|--output DIR|--size WxH|--frame-ms MS|--events FILE|--mode M|default.*spec.*exact|--mesa|--verbose|--help")
tool_test(tools_run_no_program CMD "${_run}|--frames|2" RC 2 EXPECT "no program given|Try 'fixedgl-run --help'")
tool_test(tools_run_missing_program CMD "${_run}|--|${_out}/no-such-program" RC 2
  EXPECT "fixedgl-run: [^\n]*no-such-program: No such file or directory")
tool_test(tools_run_not_in_path CMD "${_run}|fixedgl-no-such-program" RC 2
  EXPECT "fixedgl-no-such-program: program not found in PATH")
tool_test(tools_run_not_executable CMD "${_run}|--|${CMAKE_CURRENT_SOURCE_DIR}/crash.c" RC 2
  EXPECT "crash.c: not executable")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/script.sh "#!/bin/sh\necho a script\n")
file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/script.sh PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
tool_test(tools_run_not_elf CMD "${_run}|--|${CMAKE_CURRENT_BINARY_DIR}/script.sh" RC 2
  EXPECT "script.sh: not an ELF executable" REJECT "a script\n")
tool_test(tools_run_bad_option CMD "${_run}|--fames|3|--|${_student}/hello" RC 2
  EXPECT "unknown option '--fames'|Try 'fixedgl-run --help'")
tool_test(tools_run_bad_frames CMD "${_run}|--frames|0|${_student}/hello" RC 2
  EXPECT "--frames '0': expected a whole number from 1|Try 'fixedgl-run --help'")
tool_test(tools_run_bad_size CMD "${_run}|--size=640|${_student}/hello" RC 2 EXPECT "--size '640': expected WIDTHxHEIGHT")
tool_test(tools_run_bad_mode CMD "${_run}|--mode|fast|${_student}/hello" RC 2 EXPECT "--mode 'fast': expected default")
tool_test(tools_run_missing_value CMD "${_run}|--output" RC 2 EXPECT "option --output needs a value")
tool_test(tools_run_missing_events CMD "${_run}|--events|${_out}/none.events|${_student}/hello" RC 2
  EXPECT "--events '[^']*none.events': not a readable file")
tool_test(tools_run_exit_status CMD "${_run}|sh|-c|exit 7" RC 7)
tool_test(tools_run_crash CMD "${_run}|--frames|3|${_student}/crash" RC 139
  EXPECT "fixedgl-run: [^\n]*crash crashed: SIGSEGV \\(signal 11\\)")
tool_test(tools_run_verbose CMD "${_run}|--verbose|--mode|spec|--frames|2|--size|64x48|--|true" EXPECT
  "LD_LIBRARY_PATH=${FIXEDGL_LIB_DIR}|FIXEDGL_GLUT_BACKEND=headless|FIXEDGL_MODE=spec|FIXEDGL_GLUT_FRAMES=2|FIXEDGL_GLUT_SIZE=64x48|running true")
tool_test(tools_run_window_sets_backend CMD "${_run}|--verbose|--window|--|true" EXPECT "FIXEDGL_GLUT_BACKEND=window")

if(TARGET fixedgl-compare)
  # The comparison itself on crafted images with known differences.
  find_package(GTest REQUIRED)
  add_executable(tools_frame_compare_test frame_compare_test.cpp)
  target_link_libraries(tools_frame_compare_test PRIVATE fixedgl_tools_compare GTest::gtest_main)
  add_test(NAME tools_frame_compare COMMAND tools_frame_compare_test)
  set_tests_properties(tools_frame_compare PROPERTIES LABELS tools TIMEOUT 60)

  add_executable(tools_image_info image_info.cpp)
  target_include_directories(tools_image_info SYSTEM PRIVATE ${FIXEDGL_TOOLS_OIIO_INCLUDE})
  target_link_libraries(tools_image_info PRIVATE ${FIXEDGL_TOOLS_OIIO_LIB} ${FIXEDGL_TOOLS_OIIO_UTIL_LIB})
  set(_info $<TARGET_FILE:tools_image_info>)
  set(_frames ${_out}/run_spin_cube)
  tool_test(tools_run_headless_frames
    CMD "${_run}|--frames|3|--size|64x48|--output|${_frames}|--|${_student}/spin_cube"
    DEFS -DCLEAN=${_frames} -DFRAMES_DIR=${_frames} -DFRAMES=3 -DINFO=${_info} -DIMAGE_SIZE=64x48
         "-DIMAGES=${_frames}/frame_0000.png|${_frames}/frame_0002.png")
  set(_frames ${_out}/run_spin_cube_mesa)
  tool_test(tools_run_mesa_frames CMD "${_run}|--mesa|--frames|2|--output|${_frames}|${_student}/spin_cube"
    DEFS -DCLEAN=${_frames} -DFRAMES_DIR=${_frames} -DFRAMES=2)
endif()

# ---- fixedgl-compare
if(TARGET fixedgl-compare AND TARGET fixedgl_glut_mesa)
  set(_cmp $<TARGET_FILE:fixedgl-compare>)
  # Teaching programs: every frame identical to Mesa.
  foreach(case "hello|2" "smooth|2" "lit_sphere|2" "spin_cube|4")
    string(REPLACE "|" ";" c "${case}")
    list(GET c 0 p)
    list(GET c 1 n)
    set(expect "")
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(APPEND expect "frame ${i}: max delta 0, pixels differing 0, over tolerance 0, coverage mismatches 0\n|")
    endforeach()
    tool_test(tools_compare_${p} CMD "${_cmp}|--frames|${n}|--output|${_out}/compare_${p}|--|${_student}/${p}"
      EXPECT "${expect}PASS: ${n} of ${n} frames within tolerance 0/0 \\(${n} identical" REJECT "differing [1-9]"
      DEFS -DCLEAN=${_out}/compare_${p} -DINFO=${_info} -DIMAGE_SIZE=[0-9]+x[0-9]+
           "-DIMAGES=${_out}/compare_${p}/diff/frame_0000.png")
  endforeach()

  # Every teaching program of tests/programs, built as a student builds it, run
  # by fixedgl-compare on fixedgl and on Mesa: 0 differing pixels on every frame.
  get_property(_teaching GLOBAL PROPERTY FIXEDGL_TEACHING_PROGRAMS)
  foreach(entry IN LISTS _teaching)
    string(REPLACE "|" ";" e "${entry}")
    list(GET e 0 p)
    list(GET e 1 n)
    list(GET e 2 events)
    if(NOT TARGET tools_student_${p})
      student_program(${p} ${PROJECT_SOURCE_DIR}/tests/programs/${p}.c)
    endif()
    set(ev "")
    if(events)
      set(ev "|--events|${PROJECT_SOURCE_DIR}/tests/programs/${events}")
    endif()
    tool_test(tools_student_compare_${p}
      CMD "${_cmp}|--frames|${n}${ev}|--output|${_out}/student_${p}|--|${_student}/${p}"
      EXPECT "PASS: [0-9]+ of [0-9]+ frames within tolerance 0/0 \\([0-9]+ identical" REJECT "differing [1-9]"
      DEFS -DCLEAN=${_out}/student_${p})
  endforeach()

  # The same program identical in the default mode, different in spec mode (a
  # documented Mesa deviation): the comparison detects a real difference.
  set(_dev ${_out}/compare_spec_deviation)
  tool_test(tools_compare_default_mode_matches
    CMD "${_cmp}|--size|96x80|--output|${_dev}_default|${_student}/spec_deviation"
    EXPECT "frame 0: max delta 0, pixels differing 0|PASS" DEFS -DCLEAN=${_dev}_default)
  tool_test(tools_compare_detects_difference
    CMD "${_cmp}|--mode|spec|--size|96x80|--frames|2|--output|${_dev}|${_student}/spec_deviation" RC 1
    EXPECT "frame 0: max delta [1-9][0-9]*, pixels differing [1-9][0-9]*, over tolerance [1-9]|<- over tolerance|FAIL: 0 of 2 frames"
    DEFS -DCLEAN=${_dev} -DINFO=${_info} -DIMAGE_SIZE=96x80
         "-DIMAGES=${_dev}/diff/frame_0000.png|${_dev}/diff/frame_0001.png|${_dev}/fixedgl/frame_0000.png|${_dev}/mesa/frame_0000.png")
  # The same difference within a channel tolerance (D), and within a pixel count (P).
  tool_test(tools_compare_tolerance_delta
    CMD "${_cmp}|--mode|spec|--size|96x80|--tolerance|255|--output|${_dev}_delta|${_student}/spec_deviation"
    EXPECT "pixels differing [1-9][0-9]*, over tolerance 0,|PASS: 1 of 1 frames within tolerance 255/0"
    DEFS -DCLEAN=${_dev}_delta)
  tool_test(tools_compare_tolerance_pixels
    CMD "${_cmp}|--mode|spec|--size|96x80|--tolerance|0/7680|--output|${_dev}_pixels|${_student}/spec_deviation"
    EXPECT "pixels differing [1-9]|PASS: 1 of 1 frames within tolerance 0/7680" DEFS -DCLEAN=${_dev}_pixels)
  tool_test(tools_compare_crash CMD "${_cmp}|--output|${_out}/compare_crash|${_student}/crash" RC 2
    EXPECT "crash crashed on fixedgl: SIGSEGV \\(signal 11\\)" DEFS -DCLEAN=${_out}/compare_crash)
  tool_test(tools_compare_bad_tolerance CMD "${_cmp}|--tolerance|3/x|${_student}/hello" RC 2
    EXPECT "--tolerance '3/x': expected D or D/P|Try 'fixedgl-compare --help'")
  tool_test(tools_compare_help CMD "${_cmp}|--help" EXPECT
    "--frames N|--size WxH|--frame-ms MS|--events FILE|--mode M|--tolerance D\\[/P\\]|--output DIR|coverage mismatches")
  tool_test(tools_compare_not_glut CMD "${_cmp}|--output|${_out}/compare_true|true" RC 2
    EXPECT "true wrote no frames" DEFS -DCLEAN=${_out}/compare_true)
endif()

# ---- install: a temporary prefix, two consumer projects, the installed tools.
find_program(FIXEDGL_TOOLS_PKG_CONFIG pkg-config)
find_program(FIXEDGL_TOOLS_READELF readelf)
set(_sanitize "")
if(FIXEDGL_SANITIZE)
  set(_sanitize "-fsanitize=address,undefined")
endif()
add_test(NAME tools_install
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${_out}/prefix -DWORK=${_out}/install_work
          -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
          "-DSANITIZE=${_sanitize}" -DPKG_CONFIG=${FIXEDGL_TOOLS_PKG_CONFIG} -DREADELF=${FIXEDGL_TOOLS_READELF}
          -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR} -DSTUDENT=${_student}/hello -DHAS_COMPARE=$<TARGET_EXISTS:fixedgl-compare>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(tools_install PROPERTIES LABELS tools TIMEOUT 300)
