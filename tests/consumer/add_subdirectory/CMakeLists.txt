# A consumer that embeds wrenchcert's source tree (driven by
# tests/consumer/run_consumer.cmake).  EXCLUDE_FROM_ALL: only the layers this
# program links are built (core, hull, analysis), not the CLI or the rest.
cmake_minimum_required(VERSION 3.20)
project(wrenchcert_consumer_add_subdirectory LANGUAGES CXX)

set(WRENCHCERT_ROOT "" CACHE PATH "wrenchcert's source tree")
set(build_type_before "${CMAKE_BUILD_TYPE}")
# The driver leaves the build type empty on purpose (checked below); CGAL
# would otherwise warn that an unoptimised build is slow.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
add_subdirectory(${WRENCHCERT_ROOT} wrenchcert EXCLUDE_FROM_ALL)

# Embedded, wrenchcert must keep out of its parent's way.
foreach(option WRENCHCERT_BUILD_TESTS WRENCHCERT_BUILD_BENCH WRENCHCERT_INSTALL)
  if(${option})
    message(FATAL_ERROR "${option} is ON although wrenchcert is not the top-level project")
  endif()
endforeach()
foreach(target wrenchcert_tests wrenchcert_core_tests wrenchcert_bench)
  if(TARGET ${target})
    message(FATAL_ERROR "the embedded wrenchcert defined its test/bench target ${target}")
  endif()
endforeach()
if(NOT "${CMAKE_BUILD_TYPE}" STREQUAL "${build_type_before}")
  message(FATAL_ERROR "wrenchcert changed its parent's CMAKE_BUILD_TYPE from '${build_type_before}' to '${CMAKE_BUILD_TYPE}'")
endif()
foreach(target core hull analysis tools draw wrenchcert cli)
  if(NOT TARGET wrenchcert::${target})
    message(FATAL_ERROR "the embedded wrenchcert does not define wrenchcert::${target}")
  endif()
endforeach()

add_executable(seed_z ../seed_z.cpp)
target_link_libraries(seed_z PRIVATE wrenchcert::analysis)
