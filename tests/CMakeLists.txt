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
  core/io_test.cpp
  core/validate_test.cpp
  core/printable_test.cpp
  core/small_int_test.cpp
  core/linalg_fast_paths_test.cpp

  core/facet_list_check_test.cpp)
target_link_libraries(wrenchcert_core_tests PRIVATE wrenchcert::core GTest::gtest GTest::gtest_main)
# io_test reaches the internal I/O layer (src/core/io.h).
target_include_directories(wrenchcert_core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(wrenchcert_core_tests PRIVATE WRENCHCERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(wrenchcert_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The rest of the suite: white-box where it needs to be (internal headers
# are reached through src/), CLI tests through the built binary.
add_executable(wrenchcert_tests
  bad_input_test.cpp
  cases_test.cpp
  cli_io_test.cpp
  facet_limit_test.cpp
  batch_measures_test.cpp
  certificate_test.cpp
  check_cli_test.cpp
  cliff_routes_test.cpp
  certificate_completeness_test.cpp
  crosscheck_test.cpp
  crosscheck_quality_test.cpp
  degeneracy_test.cpp
  determinism_test.cpp
  differential_test.cpp
  docs_examples_test.cpp
  draw_test.cpp
  support_region_picture_test.cpp
  extreme_values_test.cpp
  export_test.cpp
  filtered_hull_test.cpp
  fixtures_test.cpp
  hostile_test.cpp
  float_lp_test.cpp
  internal_force_test.cpp
  lineality_test.cpp
  nearest_point_test.cpp
  l1_lexmin_test.cpp
  polyhedron_test.cpp
  properties_test.cpp
  quality_test.cpp
  quality_certificate_test.cpp
  stability_test.cpp
  sweep_test.cpp
  text_output_test.cpp
  scale_out_test.cpp

  verdict_route_test.cpp
  bracket_test.cpp
  small_lp_test.cpp
  exact_json_test.cpp
  guided_lp_test.cpp
  hull_membership_test.cpp)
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

# --- Layering: the dependency-direction check (tests/layering/, cmake -P
# scripts, nothing to build).
add_subdirectory(layering)

# --- Consumers (tests/consumer/): wrenchcert used as a package, the way fmt
# and CGAL are used.  Each test configures, builds and runs a tiny project in
# a fresh directory under this build tree; both check z^2 = 4489/129200 on
# the seed case.  find_package installs this build into a temporary prefix
# first (so the build must be complete); add_subdirectory compiles the
# core, hull and analysis layers again in its own tree (about 8 min the first
# time on the shared 2-core machine, about 10 s on reruns through ccache).  `ctest -L consumer` runs just these, `-LE consumer` the rest.
list(JOIN CMAKE_CXX_COMPILER_LAUNCHER "|" wrenchcert_launcher)  # a list would split the argument
set(wrenchcert_consumer_args
  -DWRENCHCERT_ROOT=${PROJECT_SOURCE_DIR}
  -DWRENCHCERT_BUILD=${PROJECT_BINARY_DIR}
  "-DGENERATOR=${CMAKE_GENERATOR}"
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  "-DLAUNCHER=${wrenchcert_launcher}"
  -DCONFIG=$<CONFIG>
  -DSANITIZE=${WRENCHCERT_SANITIZE})
if(WRENCHCERT_INSTALL)
  add_test(NAME consumer_find_package
           COMMAND ${CMAKE_COMMAND} ${wrenchcert_consumer_args} -DMODE=find_package
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/find_package
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(consumer_find_package PROPERTIES LABELS consumer TIMEOUT 900)
endif()
add_test(NAME consumer_add_subdirectory
         COMMAND ${CMAKE_COMMAND} ${wrenchcert_consumer_args} -DMODE=add_subdirectory
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/add_subdirectory
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(consumer_add_subdirectory PROPERTIES LABELS consumer TIMEOUT 3600 PROCESSORS 2)

# --- Dask over the Python module (examples/cluster/dask_batch.py,
# docs/scale-out.md#dask): registered only when the module's target exists.
# Deferred to the end of the top-level directory, so that the order in which
# tests/ and the module's directory are added does not matter.
function(wrenchcert_add_dask_test)
  if(TARGET wrenchcert_python)
    add_test(NAME scale_out.dask_batch
             COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python
                     bash ${PROJECT_SOURCE_DIR}/tests/scale_out/dask_test.sh $<TARGET_FILE:wrenchcert_cli>
                     ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/tests/dask_batch)
    set_tests_properties(scale_out.dask_batch PROPERTIES TIMEOUT 300 PROCESSORS 2)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL wrenchcert_add_dask_test)
