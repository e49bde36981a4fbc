# Shim robustness: C programs built against build/lib's libOSMesa.so.8 / libGL.so.1 that misuse
# the API (gl* without a context, exit() inside glBegin, destroying the current context, one
# context on several threads). See robustness.c; run_case.cmake judges each run.
find_package(Threads REQUIRED)
add_executable(robustness_osmesa robustness.c)
target_link_libraries(robustness_osmesa PRIVATE fixedgl_osmesa Threads::Threads)
add_executable(robustness_gl robustness.c)
target_compile_definitions(robustness_gl PRIVATE NO_OSMESA=1)
target_link_libraries(robustness_gl PRIVATE fixedgl_gl)

# The message (it contains a ';', so it is passed to run_case.cmake in a variable of its own).
set(_msg "fixedgl: gl[A-Za-z0-9]+ called with no current GL context. ignored")
# robustness_case(<test name> <program target> <case> <expected exit status> <stderr lines> [regex])
function(robustness_case name prog arg code lines)
  set(extra -DSTDERR_LINES=${lines})
  if(ARGC GREATER 5)
    list(APPEND extra "-DSTDERR_REGEX=${ARGV5}")
  endif()
  add_test(NAME robustness.${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${prog}> -DCASE=${arg} -DEXPECT_EXIT=${code} ${extra}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(robustness.${name} PROPERTIES LABELS unit TIMEOUT 60)
endfunction()
robustness_case(no_context robustness_osmesa no_context 0 1 "${_msg}")
robustness_case(no_context_libgl robustness_gl no_context 0 1 "${_msg}")
robustness_case(exit_in_begin robustness_osmesa exit_in_begin 7 1 "${_msg}")
robustness_case(exit_no_cleanup robustness_osmesa exit_no_cleanup 7 0)
robustness_case(destroy_current robustness_osmesa destroy_current 0 1 "${_msg}")
robustness_case(destroy_in_begin robustness_osmesa destroy_in_begin 0 1 "${_msg}")
robustness_case(threads robustness_osmesa threads 0 1 "${_msg}")
