# libFuzzer harnesses (docs/robustness.md#fuzzing).  libFuzzer ships with
# clang only; with another compiler this directory builds nothing.
# For coverage-guided fuzzing configure the whole tree with
#   CXX=clang++ CMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
# as tests/fuzz/run_smoke.sh does.
if(CMAKE_CXX_COMPILER_ID MATCHES Clang)
  # The parser harness needs only the CGAL-free core (fast to build).
  add_executable(fuzz_parse_case fuzz_parse_case.cpp)
  target_link_libraries(fuzz_parse_case PRIVATE wrenchcert::core)
  add_executable(fuzz_analyze fuzz_analyze.cpp)
  target_link_libraries(fuzz_analyze PRIVATE wrenchcert::wrenchcert)
  foreach(harness fuzz_parse_case fuzz_analyze)
    target_compile_options(${harness} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${harness} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
else()
  message(STATUS "wrenchcert: fuzz harnesses (tests/fuzz) need clang (libFuzzer); skipped with ${CMAKE_CXX_COMPILER_ID}")
endif()
