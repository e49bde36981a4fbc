# Reliability tests built with the normal compiler, part of the normal suite
# (label "unit"): determinism of the rendered bytes, regression tests of the
# fuzzer's findings, and a replay of the fuzz seed corpus through the fuzzer's
# own decoder (all under ASan/UBSan in the sanitizer build). The libFuzzer build itself is a separate clang project:
# libfuzzer/CMakeLists.txt, driven by run.sh.
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)

add_executable(determinism_render determinism_render.cpp)
target_link_libraries(determinism_render PRIVATE fixedgl fixedgl_gl)

add_executable(determinism_test determinism_test.cpp)
target_link_libraries(determinism_test PRIVATE fixedgl fixedgl_gl GTest::gtest_main Threads::Threads)
target_compile_definitions(determinism_test PRIVATE FIXEDGL_DETERMINISM_RENDER="$<TARGET_FILE:determinism_render>")
add_dependencies(determinism_test determinism_render)
gtest_discover_tests(determinism_test NO_PRETTY_VALUES PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Regression tests of the bugs the fuzzer found (white-box: raster set-up too).
add_executable(fuzz_regression_test fuzz_regression_test.cpp)
target_link_libraries(fuzz_regression_test PRIVATE fixedgl_internal fixedgl_gl GTest::gtest_main)
gtest_discover_tests(fuzz_regression_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(fuzz_gl_calls_replay fuzz_gl_calls.cpp fuzz_replay.cpp)
target_link_libraries(fuzz_gl_calls_replay PRIVATE fixedgl_gl fixedgl_internal)
add_test(NAME fuzz_corpus_replay COMMAND fuzz_gl_calls_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(fuzz_corpus_replay PROPERTIES LABELS unit)

# Writes the hand-made seed inputs (tests/fuzz/corpus/*.bin): make_fuzz_corpus DIR
add_executable(make_fuzz_corpus make_corpus.cpp)
