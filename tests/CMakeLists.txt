find_package(GTest REQUIRED)
include(GoogleTest)

# Independent reference implementation (no wrenchcert code), used by the
# differential tests.
add_subdirectory(oracle)

# tests/core: links wrenchcert::core only, so the build itself enforces that
# the numbers, the case reader and the certificate checker need no CGAL, no
# qhull and no LP solver.
add_executable(wrenchcert_core_tests
  core/rational_test.cpp
  core/pyramid_test.cpp
  core/validate_test.cpp)
target_link_libraries(wrenchcert_core_tests PRIVATE wrenchcert::core GTest::gtest GTest::gtest_main)
target_compile_definitions(wrenchcert_core_tests PRIVATE WRENCHCERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(wrenchcert_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The rest of the suite: white-box where it needs to be (internal headers
# are reached through src/), CLI tests through the built binary.
add_executable(wrenchcert_tests
  bad_input_test.cpp
  cases_test.cpp
  certificate_test.cpp
  crosscheck_test.cpp
  degeneracy_test.cpp
  determinism_test.cpp
  differential_test.cpp
  draw_test.cpp
  export_test.cpp
  filtered_hull_test.cpp
  fixtures_test.cpp
  float_lp_test.cpp
  internal_force_test.cpp
  polyhedron_test.cpp
  properties_test.cpp
  stability_test.cpp
  sweep_test.cpp)
target_include_directories(wrenchcert_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wrenchcert_tests PRIVATE wrenchcert::wrenchcert wrenchcert_oracle GTest::gtest GTest::gtest_main)
target_compile_definitions(wrenchcert_tests PRIVATE WRENCHCERT_HAVE_ORACLE=1)
# cddlib (exact GMP) as an independent reader of the exported .ext/.ine files.
find_library(CDDGMP_LIBRARY cddgmp REQUIRED)
target_link_libraries(wrenchcert_tests PRIVATE ${CDDGMP_LIBRARY})
target_compile_definitions(wrenchcert_tests PRIVATE WRENCHCERT_HAVE_CDDGMP=1)
target_compile_definitions(wrenchcert_tests PRIVATE
  WRENCHCERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WRENCHCERT_CLI="$<TARGET_FILE:wrenchcert_cli>")
add_dependencies(wrenchcert_tests wrenchcert_cli)
gtest_discover_tests(wrenchcert_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

add_subdirectory(fuzz)
