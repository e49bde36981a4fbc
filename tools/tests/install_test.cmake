# Installs the build into a temporary prefix and uses it as a user would:
# the files and their RPATHs, a CMake consumer (find_package), a pkg-config
# consumer, the installed fixedgl-run (and fixedgl-compare) on a teaching
# program, and the same from a copy of the prefix moved elsewhere.
#   -DBUILD_DIR -DPREFIX -DWORK -DLIBDIR -DGENERATOR -DCXX -DSANITIZE -DPKG_CONFIG
#   -DREADELF -DSOURCE -DSTUDENT -DHAS_COMPARE
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(run_out "${out}${err}" PARENT_SCOPE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}):\n${out}${err}")
  endif()
  message(STATUS "${what}: ok")
endfunction()
function(expect_match what text regex)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: '${regex}' not found in:\n${text}")
  endif()
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${PREFIX}-moved ${WORK})
file(MAKE_DIRECTORY ${WORK})
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})

set(lib ${PREFIX}/${LIBDIR}/fixedgl)
foreach(f ${lib}/libfixedgl.so.0 ${lib}/libfixedgl.so ${lib}/libGL.so.1 ${lib}/libGL.so ${lib}/libOpenGL.so.0
          ${lib}/libOSMesa.so.8 ${lib}/libglut.so.3 ${lib}/libglut.so.3.12 ${lib}/mesa/libglut.so.3
          ${lib}/mesa/libglut.so.3.12 ${lib}/mesa/libGL.so.1 ${lib}/mesa/libOpenGL.so.0
          ${PREFIX}/include/fixedgl/context.hpp ${PREFIX}/bin/fixedgl-run
          ${PREFIX}/${LIBDIR}/cmake/fixedgl/fixedglConfig.cmake ${PREFIX}/${LIBDIR}/cmake/fixedgl/fixedglTargets.cmake
          ${PREFIX}/${LIBDIR}/pkgconfig/fixedgl.pc ${PREFIX}/${LIBDIR}/pkgconfig/fixedgl-gl.pc)
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
foreach(link libOpenGL.so.0 libglut.so.3.12)
  if(NOT IS_SYMLINK ${lib}/${link})
    message(FATAL_ERROR "${lib}/${link} is not a symlink")
  endif()
endforeach()

# RPATHs: the drop-ins find each other by $ORIGIN, the Mesa side the system
# libOSMesa; nothing points back into the build tree.
foreach(f libGL.so.1 libOSMesa.so.8 libglut.so.3)
  run("readelf ${f}" ${READELF} -d ${lib}/${f})
  expect_match("RUNPATH of ${f}" "${run_out}" "R(UN)?PATH[^\n]*\\[\\$ORIGIN\\]")
endforeach()
foreach(f libfixedgl.so.0 libGL.so.1 libOSMesa.so.8 libglut.so.3 mesa/libglut.so.3 mesa/libGL.so.1 mesa/libOpenGL.so.0)
  run("readelf ${f}" ${READELF} -d ${lib}/${f})
  string(FIND "${run_out}" "${BUILD_DIR}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${f} still refers to the build tree:\n${run_out}")
  endif()
endforeach()
run("readelf mesa/libglut.so.3" ${READELF} -d ${lib}/mesa/libglut.so.3)
expect_match("RPATH of mesa/libglut.so.3" "${run_out}" "\\(RPATH\\)[^\n]*/usr/lib")

# A CMake consumer: find_package(fixedgl) -> fixedgl::fixedgl + fixedgl::GL.
set(flags "")
if(SANITIZE)
  set(flags "-DCMAKE_CXX_FLAGS=${SANITIZE}" "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZE}")
endif()
run("configure the CMake consumer" ${CMAKE_COMMAND} -S ${SOURCE}/consumer_cmake -B ${WORK}/cmake -G ${GENERATOR}
  -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release ${flags})
run("build the CMake consumer" ${CMAKE_COMMAND} --build ${WORK}/cmake)
run("run the CMake consumer" ${WORK}/cmake/consumer)
expect_match("CMake consumer" "${run_out}" "ok")

# A pkg-config consumer.
if(PKG_CONFIG)
  set(ENV{PKG_CONFIG_PATH} ${PREFIX}/${LIBDIR}/pkgconfig)
  run("pkg-config" ${PKG_CONFIG} --cflags --libs fixedgl fixedgl-gl)
  string(STRIP "${run_out}" pc)
  separate_arguments(pc UNIX_COMMAND "${pc}")
  separate_arguments(san UNIX_COMMAND "${SANITIZE}")
  run("build the pkg-config consumer" ${CXX} -std=c++20 ${san} ${SOURCE}/consumer_pkgconfig/main.cpp ${pc}
    -o ${WORK}/pkgconfig_consumer)
  run("run the pkg-config consumer" ${WORK}/pkgconfig_consumer)
  expect_match("pkg-config consumer" "${run_out}" "ok")
else()
  message(STATUS "pkg-config not found: pkg-config consumer skipped")
endif()

# The installed tools, from the prefix and from a moved copy of it.
file(COPY ${PREFIX}/ DESTINATION ${PREFIX}-moved)
foreach(p ${PREFIX} ${PREFIX}-moved)
  get_filename_component(name ${p} NAME)
  set(frames ${WORK}/frames-${name})
  run("installed fixedgl-run (${name})" ${p}/bin/fixedgl-run --verbose --frames 2 --output ${frames} -- ${STUDENT})
  expect_match("fixedgl-run's library folder" "${run_out}" "LD_LIBRARY_PATH=${p}/${LIBDIR}/fixedgl")
  file(GLOB got ${frames}/frame_*.png)
  list(LENGTH got n)
  if(NOT n EQUAL 2)
    message(FATAL_ERROR "installed fixedgl-run wrote ${n} frames, expected 2")
  endif()
endforeach()
if(HAS_COMPARE)
  run("installed fixedgl-compare" ${PREFIX}/bin/fixedgl-compare --verbose --frames 2 --output ${WORK}/compare -- ${STUDENT})
  expect_match("installed fixedgl-compare" "${run_out}" "LD_LIBRARY_PATH=${lib}/mesa")
  expect_match("installed fixedgl-compare" "${run_out}" "PASS: 2 of 2 frames")
endif()
