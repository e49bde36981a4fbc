# fixedgl_bench: fixedgl side by side with OSMesa (llvmpipe, softpipe) in one
# process, Google Benchmark. Not a test: run it with bench/run.sh.
find_package(benchmark REQUIRED)

set(FIXEDGL_BENCH_MESA_OSMESA /usr/lib/x86_64-linux-gnu/libOSMesa.so.8
    CACHE FILEPATH "The system (Mesa) libOSMesa the benchmarks compare against")
if(NOT EXISTS ${FIXEDGL_BENCH_MESA_OSMESA})
  message(WARNING "bench: ${FIXEDGL_BENCH_MESA_OSMESA} not found; fixedgl_bench will fail at run time "
                  "(Debian: apt-get install libosmesa6)")
endif()

add_executable(fixedgl_bench
  bench_main.cpp
  scenes.cpp
  ${PROJECT_SOURCE_DIR}/tests/differential/gl_api.cpp)
target_include_directories(fixedgl_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/differential)
target_compile_definitions(fixedgl_bench PRIVATE
  FIXEDGL_OSMESA_PATH="$<TARGET_FILE:fixedgl_osmesa>"
  MESA_OSMESA_PATH="${FIXEDGL_BENCH_MESA_OSMESA}")
target_link_libraries(fixedgl_bench PRIVATE benchmark::benchmark ${CMAKE_DL_LIBS})
# fixedgl's libOSMesa is dlopen'ed, not linked: build it with the benchmark.
add_dependencies(fixedgl_bench fixedgl_osmesa)
