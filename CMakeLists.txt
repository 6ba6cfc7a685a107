cmake_minimum_required(VERSION 3.20)
project(wrenchcert VERSION 0.1.0 LANGUAGES CXX)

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
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GLPK_LIBRARY glpk)
find_path(GLPK_INCLUDE_DIR glpk.h)
# Cairo draws the pictures (src/draw.cpp: SVG and PNG).
find_package(PkgConfig REQUIRED)
# qhull (reentrant) proposes candidate facets that are then verified exactly (src/filtered_hull.cpp).
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
find_path(QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# --- exact core without CGAL: numbers, model, case reader, certificate checker.
# Kept apart so that `wrenchcert check` links no hull and no LP solver.
add_library(wrenchcert_model STATIC
  src/rational.cpp src/linalg.cpp src/model.cpp src/pyramid.cpp src/case_io.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/certificate_check.cpp)
  target_sources(wrenchcert_model PRIVATE src/certificate_check.cpp)
endif()
target_include_directories(wrenchcert_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(wrenchcert_model PUBLIC nlohmann_json::nlohmann_json ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_compile_options(wrenchcert_model PRIVATE -Wall -Wextra)

# --- the exact geometry: CGAL lives in polyhedron.cpp and exact_lp.cpp only.
add_library(wrenchcert STATIC
  src/exact_lp.cpp src/polyhedron.cpp src/filtered_hull.cpp src/stability.cpp src/internal_force.cpp
  src/analyze.cpp src/report.cpp)
foreach(optional_source certificate.cpp float_lp.cpp crosscheck.cpp fixtures.cpp sweep.cpp draw.cpp export.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${optional_source})
    target_sources(wrenchcert PRIVATE src/${optional_source})
  endif()
endforeach()
target_link_libraries(wrenchcert PUBLIC wrenchcert_model PRIVATE CGAL::CGAL Eigen3::Eigen ${QHULL_R_LIBRARY})
target_include_directories(wrenchcert PRIVATE ${QHULL_R_INCLUDE_DIR})
target_compile_definitions(wrenchcert PRIVATE CGAL_EIGEN3_ENABLED)
target_compile_options(wrenchcert PRIVATE -Wall -Wextra)
if(GLPK_LIBRARY)
  target_link_libraries(wrenchcert PUBLIC ${GLPK_LIBRARY})
  target_include_directories(wrenchcert PRIVATE ${GLPK_INCLUDE_DIR})
endif()
target_link_libraries(wrenchcert PUBLIC PkgConfig::CAIRO)
add_library(wrenchcert::wrenchcert ALIAS wrenchcert)

file(GLOB WRENCHCERT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli_*.cpp)
add_executable(wrenchcert_cli src/main.cpp ${WRENCHCERT_CLI_SOURCES})
set_target_properties(wrenchcert_cli PROPERTIES OUTPUT_NAME wrenchcert)
target_link_libraries(wrenchcert_cli PRIVATE wrenchcert::wrenchcert CLI11::CLI11)
target_compile_options(wrenchcert_cli PRIVATE -Wall -Wextra)

if(WRENCHCERT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WRENCHCERT_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
