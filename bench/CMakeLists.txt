# Benchmarks (bench/run builds and runs them; see bench/RESULTS.md).
find_package(benchmark REQUIRED)
find_library(QHULL_R_LIBRARY qhull_r)
find_path(QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h)
find_library(CDDGMP_LIBRARY cddgmp)
find_path(CDD_INCLUDE_DIR cddlib/cdd.h)

if(NOT QHULL_R_LIBRARY OR NOT QHULL_R_INCLUDE_DIR OR NOT CDDGMP_LIBRARY OR NOT CDD_INCLUDE_DIR OR NOT GLPK_LIBRARY)
  message(WARNING "bench/: qhull_r, cddgmp or GLPK not found; the benchmarks are not built "
                  "(apt-get install libqhull-dev libcdd-dev libglpk-dev)")
  return()
endif()

add_executable(wrenchcert_bench bench_main.cpp families.cpp baselines.cpp cdd_hull.cpp)
target_include_directories(wrenchcert_bench PRIVATE ${PROJECT_SOURCE_DIR}/src ${QHULL_R_INCLUDE_DIR} ${CDD_INCLUDE_DIR} ${GLPK_INCLUDE_DIR})
target_link_libraries(wrenchcert_bench PRIVATE wrenchcert::wrenchcert benchmark::benchmark
                      ${QHULL_R_LIBRARY} ${CDDGMP_LIBRARY} ${GLPK_LIBRARY} ${GMP_LIBRARY})
target_compile_options(wrenchcert_bench PRIVATE -Wall -Wextra)

# One iteration of every benchmark on the families up to 40 generators, and
# the three-way facet-count check on them (exit status 3 on a mismatch).
add_test(NAME bench_smoke COMMAND wrenchcert_bench --smoke --benchmark_min_time=0)
set_tests_properties(bench_smoke PROPERTIES TIMEOUT 120)

# The C++ side of bench/python_overhead.py (Python call overhead).
add_executable(wrenchcert_python_overhead python_overhead.cpp families.cpp)
target_link_libraries(wrenchcert_python_overhead PRIVATE wrenchcert::wrenchcert)
target_compile_options(wrenchcert_python_overhead PRIVATE -Wall -Wextra)
