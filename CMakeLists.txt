cmake_minimum_required(VERSION 3.20)
project(wrenchcert VERSION 0.1.0 LANGUAGES CXX)

# Layers (docs/architecture.md): each folder of src/ is one library, and a
# layer may include and link only the layers below it:
#   core <- hull <- analysis <- tools <- draw <- cli
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WRENCHCERT_BUILD_TESTS "Build the test suite" ON)
option(WRENCHCERT_BUILD_BENCH "Build the benchmarks (bench/)" ON)
option(WRENCHCERT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

if(WRENCHCERT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
# GLPK proposes LP bases and separators that are verified exactly (src/hull/float_guidance.cpp)
# and runs the seed's float LPs that crosscheck judges (src/tools/seed_float_lp.cpp).
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
# qhull (reentrant) proposes candidate facets that are then verified exactly (src/hull/filtered_hull.cpp).
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
find_path(QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h REQUIRED)
# Cairo draws the pictures (src/draw/).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

function(wrenchcert_layer target)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()

# --- core: numbers, linear algebra, model, pyramids, case reading, the certificate checker.
# GMP and nlohmann-json only, so that `wrenchcert check` links no hull and no LP solver.
add_library(wrenchcert_core STATIC
  src/core/error.cpp
  src/core/rational.cpp
  src/core/linalg.cpp
  src/core/model.cpp
  src/core/pyramid.cpp
  src/core/exact_json.cpp
  src/core/case_io.cpp
  src/core/io.cpp
  src/core/certificate_check.cpp
  src/core/certificate_completeness_check.cpp)
wrenchcert_layer(wrenchcert_core)
target_link_libraries(wrenchcert_core PUBLIC nlohmann_json::nlohmann_json ${GMPXX_LIBRARY} ${GMP_LIBRARY})
add_library(wrenchcert::core ALIAS wrenchcert_core)

# --- hull: the exact polyhedron.  CGAL, qhull and GLPK stay private to it.
add_library(wrenchcert_hull STATIC
  src/hull/polyhedron.cpp
  src/hull/cgal_hull.cpp
  src/hull/filtered_hull.cpp
  src/hull/exact_lp.cpp
  src/hull/origin_in_hull.cpp
  src/hull/float_guidance.cpp
  src/hull/glpk.cpp
  src/hull/box_truncation.cpp
  src/hull/lineality.cpp)
wrenchcert_layer(wrenchcert_hull)
target_link_libraries(wrenchcert_hull PUBLIC wrenchcert_core PRIVATE CGAL::CGAL Eigen3::Eigen ${QHULL_R_LIBRARY} ${GLPK_LIBRARY})
target_include_directories(wrenchcert_hull PRIVATE ${QHULL_R_INCLUDE_DIR} ${GLPK_INCLUDE_DIR})
target_compile_definitions(wrenchcert_hull PRIVATE CGAL_EIGEN3_ENABLED)

# --- analysis: stability, internal force, analyze, certificate, report.
add_library(wrenchcert_analysis STATIC
  src/analysis/stability.cpp
  src/analysis/internal_force.cpp
  src/analysis/analyze.cpp
  src/analysis/certificate.cpp
  src/analysis/certificate_completeness.cpp
  src/analysis/report.cpp)
wrenchcert_layer(wrenchcert_analysis)
target_link_libraries(wrenchcert_analysis PUBLIC wrenchcert_hull)

# --- tools: crosscheck and the seed's float LPs, fixtures, export, sweep.
add_library(wrenchcert_tools STATIC
  src/tools/crosscheck.cpp
  src/tools/seed_float_lp.cpp
  src/tools/fixtures.cpp
  src/tools/export.cpp
  src/tools/sweep_expression.cpp
  src/tools/sweep_spec.cpp
  src/tools/sweep_run.cpp
  src/tools/sweep_output.cpp)
wrenchcert_layer(wrenchcert_tools)
target_link_libraries(wrenchcert_tools PUBLIC wrenchcert_analysis PRIVATE Eigen3::Eigen ${GLPK_LIBRARY})
target_include_directories(wrenchcert_tools PRIVATE ${GLPK_INCLUDE_DIR})

# --- draw: pictures.  Cairo is private to it.
add_library(wrenchcert_draw STATIC
  src/draw/canvas.cpp
  src/draw/sweep_maps.cpp
  src/draw/polyhedron_picture.cpp)
wrenchcert_layer(wrenchcert_draw)
target_link_libraries(wrenchcert_draw PUBLIC wrenchcert_tools PRIVATE PkgConfig::CAIRO)

# The whole library, as consumers link it.
add_library(wrenchcert INTERFACE)
target_link_libraries(wrenchcert INTERFACE wrenchcert_draw)
add_library(wrenchcert::wrenchcert ALIAS wrenchcert)

# --- cli: main and one file per command (each registers itself).
add_executable(wrenchcert_cli
  src/cli/main.cpp
  src/cli/cmd_analyze.cpp
  src/cli/cmd_certify.cpp
  src/cli/cmd_check.cpp
  src/cli/cmd_crosscheck.cpp
  src/cli/cmd_draw.cpp
  src/cli/cmd_export.cpp
  src/cli/cmd_sweep.cpp)
set_target_properties(wrenchcert_cli PROPERTIES OUTPUT_NAME wrenchcert)
target_include_directories(wrenchcert_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wrenchcert_cli PRIVATE wrenchcert::wrenchcert CLI11::CLI11)
target_compile_options(wrenchcert_cli PRIVATE -Wall -Wextra)

if(WRENCHCERT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WRENCHCERT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
