# Conformance suite: every scene rendered by the system OSMesa (Mesa 22.3.6, llvmpipe)
# and by fixedgl's libOSMesa, compared pixel by pixel. See conformance/README.md.
#
# Works as a subdirectory of the fixedgl project (the fixedgl side is built when the
# target fixedgl_osmesa exists) and standalone:
#   cmake -S conformance -B /tmp/confbuild [-DCONFORMANCE_SELFTEST=ON]
#         [-DFIXEDGL_OSMESA_LIBRARY=/path/to/fixedgl/build/lib/libOSMesa.so.8]

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(fixedgl_conformance VERSION 0.1.0 LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_C_STANDARD 11)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../cmake/Warnings.cmake)
    option(FIXEDGL_SANITIZE "ASan+UBSan" OFF)
    include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/Warnings.cmake)
  else()
    add_compile_options(-Wall -Wextra -Wpedantic -Werror -ffp-contract=off -fno-fast-math)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  if(FIXEDGL_OSMESA_LIBRARY)
    add_library(fixedgl_osmesa SHARED IMPORTED)
    set_target_properties(fixedgl_osmesa PROPERTIES IMPORTED_LOCATION ${FIXEDGL_OSMESA_LIBRARY})
  endif()
endif()

enable_testing()

# ---- dependencies ---------------------------------------------------------------------
find_library(CONF_SYSTEM_OSMESA NAMES OSMesa
             PATHS /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib NO_DEFAULT_PATH)
find_path(CONF_OSMESA_INCLUDE GL/osmesa.h)
# OpenImageIO is located by hand: Debian 12's OpenImageIOConfig.cmake references
# /usr/include/opencv4 (not installed without libopencv-dev), which fails generation.
find_path(CONF_OIIO_INCLUDE OpenImageIO/imagebufalgo.h)
find_library(CONF_OIIO_LIB OpenImageIO)
find_library(CONF_OIIO_UTIL_LIB OpenImageIO_Util)
find_package(ZLIB QUIET)
if(NOT CONF_SYSTEM_OSMESA OR NOT CONF_OSMESA_INCLUDE OR NOT CONF_OIIO_INCLUDE OR NOT CONF_OIIO_LIB
   OR NOT CONF_OIIO_UTIL_LIB)
  message(WARNING "conformance: suite disabled. Needs the system OSMesa (Debian: libosmesa6-dev) "
                  "and OpenImageIO (libopenimageio-dev). OSMesa: '${CONF_SYSTEM_OSMESA}', "
                  "osmesa.h: '${CONF_OSMESA_INCLUDE}', OpenImageIO: '${CONF_OIIO_LIB}'")
  return()
endif()
if(NOT TARGET conf_oiio)
  add_library(conf_oiio INTERFACE)
  target_include_directories(conf_oiio SYSTEM INTERFACE ${CONF_OIIO_INCLUDE})
  target_link_libraries(conf_oiio INTERFACE ${CONF_OIIO_LIB} ${CONF_OIIO_UTIL_LIB})
endif()

option(CONFORMANCE_SELFTEST
       "Build a stand-in 'fixedgl' runner against the system OSMesa and harness self-tests (negative controls)" OFF)
option(CONFORMANCE_SOFTPIPE "Run softpipe as a (non-gating) second opinion" ON)
set(CONFORMANCE_REPS 5 CACHE STRING "Timed repetitions per frame (the median is reported)")
set(CONFORMANCE_REPORT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/report CACHE PATH "Where index.html / REPORT.md go")
set(CONF_WORK_DIR ${CMAKE_CURRENT_BINARY_DIR}/work)
set(CONF_LIST_FILE ${CMAKE_CURRENT_BINARY_DIR}/scenes.list)

# ---- scenes: one object library, linked into every runner -------------------------------
file(GLOB CONF_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.c)
list(SORT CONF_SCENE_SOURCES)
set(CONF_REGISTRY_DECLS "")
set(CONF_REGISTRY_ENTRIES "")
foreach(src IN LISTS CONF_SCENE_SOURCES)
  get_filename_component(group ${src} NAME_WE)
  if(group STREQUAL "common" OR group STREQUAL "spec_eq")  # helpers, not scene groups
    continue()
  endif()
  string(APPEND CONF_REGISTRY_DECLS "extern const conf_scene conf_scenes_${group}[];\n")
  string(APPEND CONF_REGISTRY_ENTRIES "    { \"${group}\", conf_scenes_${group} },\n")
endforeach()
configure_file(scenes/registry.c.in ${CMAKE_CURRENT_BINARY_DIR}/registry.c @ONLY)

add_library(conf_scenes OBJECT ${CONF_SCENE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/registry.c)
target_include_directories(conf_scenes PUBLIC include scenes ${CONF_OSMESA_INCLUDE})
set_target_properties(conf_scenes PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

# A runner = the scenes + runner.cpp + one libOSMesa (which also exports the gl* entry points).
function(conf_add_runner name side_fixedgl selftest lib expected_lib)
  add_executable(${name} runner/runner.cpp runner/png_write.c $<TARGET_OBJECTS:conf_scenes>)
  target_include_directories(${name} PRIVATE include runner ${CONF_OSMESA_INCLUDE})
  target_compile_definitions(${name} PRIVATE CONF_SIDE_FIXEDGL=${side_fixedgl} CONF_SELFTEST=${selftest}
                             "CONF_EXPECTED_LIB=\"${expected_lib}\"")
  target_link_libraries(${name} PRIVATE ${lib} ${CMAKE_DL_LIBS} m)
  if(ZLIB_FOUND)
    target_compile_definitions(${name} PRIVATE CONF_HAVE_ZLIB=1)
    target_link_libraries(${name} PRIVATE ZLIB::ZLIB)
  endif()
endfunction()

conf_add_runner(conf_runner_osmesa 0 0 ${CONF_SYSTEM_OSMESA} ${CONF_SYSTEM_OSMESA})
# The scene list for CTest is written (and the registry validated) at build time.
add_custom_command(TARGET conf_runner_osmesa POST_BUILD
                   COMMAND conf_runner_osmesa --write-list ${CONF_LIST_FILE}
                   COMMENT "conformance: validating the scene registry, writing scenes.list")

set(CONF_FGL_RUNNER "none")
set(CONF_FGL_LABEL "fixedgl")
set(CONF_SIDE "none")
if(TARGET fixedgl_osmesa)
  conf_add_runner(conf_runner_fixedgl 1 0 fixedgl_osmesa $<TARGET_FILE:fixedgl_osmesa>)
  set(CONF_FGL_RUNNER $<TARGET_FILE:conf_runner_fixedgl>)
  set(CONF_SIDE "fixedgl")
endif()
if(CONFORMANCE_SELFTEST)
  # Stand-in "fixedgl" side built against the system OSMesa: identical images expected.
  conf_add_runner(conf_runner_selftest 1 1 ${CONF_SYSTEM_OSMESA} ${CONF_SYSTEM_OSMESA})
  if(NOT TARGET fixedgl_osmesa)
    set(CONF_FGL_RUNNER $<TARGET_FILE:conf_runner_selftest>)
    set(CONF_FGL_LABEL "selftest")
    set(CONF_SIDE "selftest")
  endif()
endif()
if(CONF_SIDE STREQUAL "none")
  message(STATUS "conformance: no fixedgl side (target fixedgl_osmesa not defined); scene tests will SKIP")
else()
  message(STATUS "conformance: fixedgl side = ${CONF_SIDE}")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fixedgl_side.txt "${CONF_SIDE}\n")

# ---- tools (OpenImageIO, no GL) ---------------------------------------------------------
# conf_check does not load OpenImageIO (see tools/check.cpp): it compares the raw frames and
# writes its heat maps with the suite's PNG writer; conf_report (one process per run) reads every
# PNG back with OIIO and cross-checks OIIO::ImageBufAlgo::compare against conf_check's counts.
add_executable(conf_check tools/check.cpp runner/png_write.c)
target_include_directories(conf_check PRIVATE runner include)
if(ZLIB_FOUND)
  target_compile_definitions(conf_check PRIVATE CONF_HAVE_ZLIB=1)
  target_link_libraries(conf_check PRIVATE ZLIB::ZLIB)
endif()
add_executable(conf_report tools/report.cpp)
target_link_libraries(conf_report PRIVATE conf_oiio)

add_dependencies(conf_check conf_runner_osmesa)
if(TARGET conf_runner_fixedgl)
  add_dependencies(conf_check conf_runner_fixedgl)
endif()
if(TARGET conf_runner_selftest)
  add_dependencies(conf_check conf_runner_selftest)
endif()

# ---- CTest: one test per scene (discovered from scenes.list at ctest time) --------------
set(CONF_CHECK_ARGS --work ${CONF_WORK_DIR} --ref $<TARGET_FILE:conf_runner_osmesa> --fgl ${CONF_FGL_RUNNER}
    --fgl-label ${CONF_FGL_LABEL} --reps ${CONFORMANCE_REPS})
if(NOT CONFORMANCE_SOFTPIPE)
  list(APPEND CONF_CHECK_ARGS --softpipe 0)
endif()
if(CONF_SIDE STREQUAL "selftest")
  list(APPEND CONF_CHECK_ARGS --fgl-env GALLIUM_DRIVER=llvmpipe)
endif()
set(CONF_CHECK_ARGS_STR "")
foreach(a IN LISTS CONF_CHECK_ARGS)
  string(APPEND CONF_CHECK_ARGS_STR " \"${a}\"")
endforeach()
set(CONF_CHECK_EXE $<TARGET_FILE:conf_check>)
set(CONF_NOT_BUILT_SCRIPT ${CMAKE_CURRENT_BINARY_DIR}/conf_not_built.cmake)
file(WRITE ${CONF_NOT_BUILT_SCRIPT}
     "message(FATAL_ERROR \"conformance: ${CONF_LIST_FILE} is missing: build first (cmake --build ${CMAKE_BINARY_DIR})\")\n")
configure_file(cmake/ConfTests.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ConfTests.cmake.gen @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ConfTests.cmake
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/ConfTests.cmake.gen)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/ConfTests.cmake)

add_test(NAME conformance.prepare COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:conf_runner_osmesa>
         -DWORK=${CONF_WORK_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/prepare.cmake)
set_tests_properties(conformance.prepare PROPERTIES LABELS conformance FIXTURES_SETUP conf_suite)
set(CONF_REPORT_ARGS --list ${CONF_LIST_FILE} --work ${CONF_WORK_DIR} --out ${CONFORMANCE_REPORT_DIR}
    --side ${CONF_SIDE})
add_test(NAME conformance.report COMMAND conf_report ${CONF_REPORT_ARGS})
set_tests_properties(conformance.report PROPERTIES LABELS conformance FIXTURES_CLEANUP conf_suite)

# Tests for the tests (need the real fixedgl side): a wrong spec-equation value must FAIL the
# "Mesa deviates" check, and so must a control probe whose expected value is wrong.
if(CONF_SIDE STREQUAL "fixedgl")
  set(CONF_SPEC_ST_ARGS --ref $<TARGET_FILE:conf_runner_osmesa> --fgl ${CONF_FGL_RUNNER} --reps 1 --softpipe 0)
  add_test(NAME conformance.selftest.spec_expected_plus1
           COMMAND conf_check --scene dev_light_at_vertex ${CONF_SPEC_ST_ARGS} --spec-perturb 1
                   --work ${CMAKE_CURRENT_BINARY_DIR}/selftest-spec/plus1)
  add_test(NAME conformance.selftest.spec_expected_minus1
           COMMAND conf_check --scene dev_pow00 ${CONF_SPEC_ST_ARGS} --spec-perturb -1
                   --work ${CMAKE_CURRENT_BINARY_DIR}/selftest-spec/minus1)
  add_test(NAME conformance.selftest.spec_unperturbed
           COMMAND conf_check --scene dev_light_at_vertex ${CONF_SPEC_ST_ARGS}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/selftest-spec/none)
  set_tests_properties(conformance.selftest.spec_expected_plus1 conformance.selftest.spec_expected_minus1 PROPERTIES
                       PASS_REGULAR_EXPRESSION "FAIL .*spec mode differs from the spec equations"
                       LABELS "conformance;harness-selftest")
  set_tests_properties(conformance.selftest.spec_unperturbed PROPERTIES
                       PASS_REGULAR_EXPRESSION "bit-exact .*spec mode: 8/8 probes"
                       LABELS "conformance;harness-selftest")
endif()

# Negative controls for the OIIO cross-check in conf_report (falsified counts, a PNG that no
# longer matches its raw frame): conf_report must refuse both.
if(NOT CONF_SIDE STREQUAL "none")
  set(_oiio_env "")
  if(CONF_SIDE STREQUAL "selftest")
    set(_oiio_env -DFGL_ENV=GALLIUM_DRIVER=llvmpipe)
  endif()
  foreach(mode counts raw)
    add_test(NAME conformance.selftest.oiio_${mode}
             COMMAND ${CMAKE_COMMAND} -DCHECK=$<TARGET_FILE:conf_check> -DREPORT=$<TARGET_FILE:conf_report>
                     -DREF=$<TARGET_FILE:conf_runner_osmesa> -DFGL=${CONF_FGL_RUNNER} ${_oiio_env}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/selftest-oiio/${mode} -DMODE=${mode}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/selftest_oiio.cmake)
    set_tests_properties(conformance.selftest.oiio_${mode} PROPERTIES LABELS "conformance;harness-selftest")
  endforeach()
endif()

add_custom_target(conformance-report COMMAND conf_report ${CONF_REPORT_ARGS} USES_TERMINAL
                  COMMENT "conformance: writing ${CONFORMANCE_REPORT_DIR}")
include(ProcessorCount)
ProcessorCount(CONF_NPROC)
if(CONF_NPROC EQUAL 0)
  set(CONF_NPROC 2)
endif()
add_custom_target(conformance
                  COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${CMAKE_CURRENT_BINARY_DIR} -L conformance
                          -j ${CONF_NPROC} --output-on-failure
                  DEPENDS conf_check conf_report USES_TERMINAL
                  COMMENT "conformance: running the suite")

# ---- harness self-tests (negative controls), label harness-selftest -----------------
if(CONFORMANCE_SELFTEST)
  set(ST_WORK ${CMAKE_CURRENT_BINARY_DIR}/selftest-work)
  set(ST_ARGS --scene light_directional --ref $<TARGET_FILE:conf_runner_osmesa> --fgl $<TARGET_FILE:conf_runner_selftest>
      --fgl-label selftest --fgl-env GALLIUM_DRIVER=llvmpipe --reps 1 --softpipe 0)
  # conf_selftest(<name> <expected output regex> [extra conf_check args...]); each has its own work dir
  function(conf_selftest name regex)
    add_test(NAME selftest.${name} COMMAND conf_check ${ST_ARGS} --work ${ST_WORK}/${name} ${ARGN})
    set_tests_properties(selftest.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}" LABELS harness-selftest)
  endfunction()
  # identical images -> bit-exact
  conf_selftest(identical "bit-exact +max +0 +diff +0 ")
  # one channel of one pixel off by 1 -> FAIL at 0/0
  conf_selftest(one_step "FAIL +max +1 +diff +1 +over +1 " --perturb px:64:64:1)
  # the same difference accepted by a 1/1 tolerance -> within
  conf_selftest(within "within +max +1 +diff +1 +over +0 " --perturb px:64:64:1 --tol 1/1)
  # 2 pixels over a 1/1 tolerance -> FAIL
  conf_selftest(over "FAIL +max +7 +diff +2 +over +2 " --perturb px:64:64:5,px:65:64:-7 --tol 1/1)
  # a background pixel drawn (and a drawn pixel cleared) -> 2 coverage mismatches
  conf_selftest(coverage "FAIL .* cov +2 " --perturb cov:0:0,cov:64:64)
  # one depth value off by 1 (colour identical) -> FAIL on depth
  conf_selftest(depth "FAIL +max +0 +diff +0 .*depth max 1 diff 1 .*depth: 1 px over" --perturb z:64:64:1)
  # the reference runner refuses a non-llvmpipe renderer
  add_test(NAME selftest.refuse_softpipe COMMAND conf_runner_osmesa --scene light_directional --mode reference
           --out ${ST_WORK}/refuse)
  set_tests_properties(selftest.refuse_softpipe PROPERTIES ENVIRONMENT GALLIUM_DRIVER=softpipe
                       PASS_REGULAR_EXPRESSION "refusing: GL_RENDERER is 'softpipe'" LABELS harness-selftest)
endif()
