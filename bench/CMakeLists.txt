# Benchmarks (bench/run builds and runs them; see bench/RESULTS.md).
find_package(benchmark REQUIRED)
find_library(QHULL_R_LIBRARY qhull_r)
find_path(QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h)
find_library(CDDGMP_LIBRARY cddgmp)
find_path(CDD_INCLUDE_DIR cddlib/cdd.h)
# The exact anchors beside cddlib: lrslib (reverse search) and Normaliz.
find_library(LRS_LIBRARY lrs)
find_path(LRS_INCLUDE_DIR lrslib/lrslib.h)
find_library(NORMALIZ_LIBRARY normaliz)
find_path(NORMALIZ_INCLUDE_DIR libnormaliz/libnormaliz.h)
find_library(GMPXX_LIBRARY gmpxx)
# Debian's Normaliz is built with e-antic: its headers instantiate e-antic's
# number-field class, so the bench links libeanticxx when it is there.
find_library(EANTICXX_LIBRARY eanticxx)
if(NOT EANTICXX_LIBRARY)
  set(EANTICXX_LIBRARY "")
endif()

if(NOT QHULL_R_LIBRARY OR NOT QHULL_R_INCLUDE_DIR OR NOT CDDGMP_LIBRARY OR NOT CDD_INCLUDE_DIR OR NOT GLPK_LIBRARY
   OR NOT LRS_LIBRARY OR NOT LRS_INCLUDE_DIR OR NOT NORMALIZ_LIBRARY OR NOT NORMALIZ_INCLUDE_DIR)
  message(WARNING "bench/: qhull_r, cddgmp, lrslib, Normaliz or GLPK not found; the benchmarks are not built "
                  "(apt-get install libqhull-dev libcdd-dev liblrs-dev libnormaliz-dev libglpk-dev)")
  return()
endif()

add_executable(wrenchcert_bench bench_main.cpp families.cpp baselines.cpp cdd_hull.cpp lrs_hull.cpp
               normaliz_hull.cpp throughput.cpp)
target_include_directories(wrenchcert_bench PRIVATE ${PROJECT_SOURCE_DIR}/src ${QHULL_R_INCLUDE_DIR} ${CDD_INCLUDE_DIR}
                           ${GLPK_INCLUDE_DIR} ${LRS_INCLUDE_DIR} ${NORMALIZ_INCLUDE_DIR})
target_link_libraries(wrenchcert_bench PRIVATE wrenchcert::wrenchcert benchmark::benchmark
                      ${QHULL_R_LIBRARY} ${CDDGMP_LIBRARY} ${LRS_LIBRARY} ${NORMALIZ_LIBRARY} ${EANTICXX_LIBRARY} ${GMPXX_LIBRARY}
                      ${GLPK_LIBRARY} ${GMP_LIBRARY})
target_compile_options(wrenchcert_bench PRIVATE -Wall -Wextra)
wrenchcert_use_allocator(wrenchcert_bench)

# One iteration of every benchmark on the families up to 40 generators (not
# the slow-by-design long-number and cyclic ones), the facet-count check of
# all five methods and the verdict-first route's agreement on them (exit
# status 3 on a mismatch), the throughput family on 200 cases, and a row
# stopped by a limit (the 6 x 8 bowl with --max-facets 50).
add_test(NAME bench_smoke COMMAND wrenchcert_bench --smoke --benchmark_min_time=0)
set_tests_properties(bench_smoke PROPERTIES TIMEOUT 120)

# The C++ side of bench/python_overhead.py (Python call overhead).
add_executable(wrenchcert_python_overhead python_overhead.cpp families.cpp)
target_link_libraries(wrenchcert_python_overhead PRIVATE wrenchcert::wrenchcert)
target_compile_options(wrenchcert_python_overhead PRIVATE -Wall -Wextra)
