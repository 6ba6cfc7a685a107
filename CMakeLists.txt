cmake_minimum_required(VERSION 3.20)
# The version is written here only; cmake/version.h.in carries it into
# <wrenchcert/version.h> and wrenchcertConfigVersion.cmake into the package.
project(wrenchcert VERSION 0.1.0 LANGUAGES CXX)

# Layers (docs/architecture.md): each folder of src/ is one library, and a
# layer may include and link only the layers below it:
#   core <- hull <- analysis <- tools <- draw <- cli

# --- Top level or embedded (add_subdirectory, FetchContent), as fmt decides:
# tests, benchmarks and the install rules default ON only when wrenchcert is
# the project being built, and a parent's build type is never touched.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(WRENCHCERT_TOP_LEVEL ON)
else()
  set(WRENCHCERT_TOP_LEVEL OFF)
endif()
if(WRENCHCERT_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(NOT DEFINED CMAKE_CXX_STANDARD)  # the layers also require C++17 of their users (wrenchcert_layer)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
endif()

option(WRENCHCERT_BUILD_TESTS "Build the test suite" ${WRENCHCERT_TOP_LEVEL})
option(WRENCHCERT_BUILD_BENCH "Build the benchmarks (bench/)" ${WRENCHCERT_TOP_LEVEL})
option(WRENCHCERT_INSTALL "Generate the install rules and the CMake package (wrenchcertConfig.cmake)" ${WRENCHCERT_TOP_LEVEL})
option(WRENCHCERT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# The Python module (python/, docs/python.md): ON by default when pybind11,
# the Python 3 development files and numpy are found (python/detect.cmake),
# except in sanitizer builds (an ASan module cannot load into a plain python3).
if(WRENCHCERT_TOP_LEVEL AND NOT WRENCHCERT_SANITIZE)
  include(${PROJECT_SOURCE_DIR}/python/detect.cmake)
endif()
option(WRENCHCERT_PYTHON "Build the Python module wrenchcert (pybind11)" ${WRENCHCERT_PYTHON_AVAILABLE})

if(WRENCHCERT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- The executables' allocator.  The exact arithmetic allocates a GMP
# number per rational, so malloc is a fifth to a quarter of a small case's
# instructions under glibc; mimalloc (Debian libmimalloc-dev) takes a third
# off the total (bench/RESULTS.md).  Only executables link it (the CLI, the
# benchmarks); the libraries and the Python module leave the allocator to
# the process that uses them.  Off under the sanitizers, which replace malloc.
option(WRENCHCERT_MIMALLOC "Link the executables (CLI, benchmarks) against mimalloc" ${WRENCHCERT_TOP_LEVEL})
set(WRENCHCERT_ALLOCATOR "")
if(WRENCHCERT_MIMALLOC)
  if(WRENCHCERT_SANITIZE OR CMAKE_CXX_FLAGS MATCHES "sanitize")
    message(STATUS "wrenchcert: mimalloc not linked (sanitizer build)")
  else()
    find_package(mimalloc CONFIG QUIET)
    if(mimalloc_FOUND)
      set(WRENCHCERT_ALLOCATOR mimalloc)
    else()
      message(WARNING "wrenchcert: mimalloc not found (Debian: libmimalloc-dev); the executables use the C library's malloc")
    endif()
  endif()
endif()
# Linked even though no symbol of it is referenced (--no-as-needed): the
# library replaces malloc and free by being loaded before the C library.
function(wrenchcert_use_allocator target)
  if(WRENCHCERT_ALLOCATOR)
    target_link_libraries(${target} PRIVATE "-Wl,--push-state,--no-as-needed" ${WRENCHCERT_ALLOCATOR} "-Wl,--pop-state")
    target_compile_definitions(${target} PRIVATE WRENCHCERT_WITH_MIMALLOC=1)
  endif()
endfunction()

include(GNUInstallDirs)  # CMAKE_INSTALL_INCLUDEDIR etc., used by wrenchcert_layer and the install rules

# Third-party libraries as imported targets (wrenchcert::internal_gmp, ...),
# shared with the installed package config.
include(${PROJECT_SOURCE_DIR}/cmake/wrenchcertDependencies.cmake)

# <wrenchcert/version.h>, generated into the build tree's include/.
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in ${PROJECT_BINARY_DIR}/include/wrenchcert/version.h @ONLY)

# Common settings of a layer library: public headers from include/ (and the
# generated version.h) when building, from the install's include directory
# when installed; internal headers from src/, never exported.
function(wrenchcert_layer target)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_features(${target} PUBLIC cxx_std_17)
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
  src/core/printable.cpp
  src/core/certificate_check.cpp
  src/core/certificate_completeness_check.cpp
  src/core/quality_certificate_check.cpp
  src/core/validate.cpp
  src/core/small_int.cpp
  src/core/number_work.cpp)
wrenchcert_layer(wrenchcert_core)
target_link_libraries(wrenchcert_core PUBLIC nlohmann_json::nlohmann_json wrenchcert::internal_gmpxx)
add_library(wrenchcert::core ALIAS wrenchcert_core)

# --- hull: the exact polyhedron.  CGAL, qhull and GLPK stay private to it.
add_library(wrenchcert_hull STATIC
  src/hull/polyhedron.cpp
  src/hull/cgal_hull.cpp
  src/hull/filtered_hull.cpp
  src/hull/exact_lp.cpp
  src/hull/origin_in_hull.cpp
  src/hull/float_guidance.cpp
  src/hull/l1_lexmin.cpp
  src/hull/guided_lp.cpp
  src/hull/glpk.cpp
  src/hull/hull_limits.cpp
  src/hull/box_truncation.cpp
  src/hull/lineality.cpp
  src/hull/hull_volume.cpp
  src/hull/minkowski_sum.cpp
  src/hull/float_gws.cpp
  src/hull/small_lp.cpp)
wrenchcert_layer(wrenchcert_hull)
# Eigen is header-only: BUILD_INTERFACE keeps it out of the installed link interface.
target_link_libraries(wrenchcert_hull PUBLIC wrenchcert_core
                      PRIVATE CGAL::CGAL $<BUILD_INTERFACE:Eigen3::Eigen> wrenchcert::internal_qhull_r wrenchcert::internal_glpk)
target_compile_definitions(wrenchcert_hull PRIVATE CGAL_EIGEN3_ENABLED)

# --- analysis: stability, internal force, analyze, certificate, report.
add_library(wrenchcert_analysis STATIC
  src/analysis/stability.cpp
  src/analysis/nearest_point_guided.cpp
  src/analysis/internal_force.cpp
  src/analysis/analyze.cpp
  src/analysis/certificate.cpp
  src/analysis/certificate_completeness.cpp
  src/analysis/quality_certificate.cpp
  src/analysis/report.cpp
  src/analysis/quality.cpp
  src/analysis/generator_margin.cpp
  src/analysis/support_region.cpp

  src/analysis/measures.cpp
  src/analysis/verdict_route.cpp
  src/analysis/bracket.cpp)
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
  src/tools/sweep_output.cpp
  src/tools/parallel.cpp
  src/tools/shard.cpp
  src/tools/journal.cpp
  src/tools/batch.cpp
  src/tools/certify.cpp
  src/tools/merge.cpp
  src/tools/sweep_shard.cpp)
wrenchcert_layer(wrenchcert_tools)
target_link_libraries(wrenchcert_tools PUBLIC wrenchcert_analysis PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen> wrenchcert::internal_glpk)

# --- draw: pictures.  Cairo is private to it.
add_library(wrenchcert_draw STATIC
  src/draw/canvas.cpp
  src/draw/sweep_maps.cpp
  src/draw/polyhedron_picture.cpp
  src/draw/support_region_picture.cpp)
wrenchcert_layer(wrenchcert_draw)
target_link_libraries(wrenchcert_draw PUBLIC wrenchcert_tools PRIVATE wrenchcert::internal_cairo)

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
  src/cli/cmd_sweep.cpp
  src/cli/cmd_batch.cpp
  src/cli/cmd_merge.cpp
  src/cli/sweep_outputs.cpp)
set_target_properties(wrenchcert_cli PROPERTIES OUTPUT_NAME wrenchcert)
target_include_directories(wrenchcert_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wrenchcert_cli PRIVATE wrenchcert::wrenchcert CLI11::CLI11)
wrenchcert_use_allocator(wrenchcert_cli)
target_compile_options(wrenchcert_cli PRIVATE -Wall -Wextra)

# --- Packaging: install rules, the exported targets, wrenchcertConfig.cmake.
include(${PROJECT_SOURCE_DIR}/cmake/wrenchcertPackage.cmake)

if(WRENCHCERT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WRENCHCERT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WRENCHCERT_PYTHON)
  add_subdirectory(python)
endif()
