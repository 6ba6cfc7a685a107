# Configures, builds and runs one consumer project in a fresh directory
# (cmake -P; registered as CTest tests by tests/CMakeLists.txt, label "consumer").
#
#   -DMODE=find_package     install this build into WORK_DIR/stage, check the
#                           install (headers, relocatability), move it to
#                           WORK_DIR/prefix, then find_package it from there;
#   -DMODE=add_subdirectory embed the source tree WRENCHCERT_ROOT.
#
# Also: WRENCHCERT_BUILD (this build tree), WORK_DIR, GENERATOR, CXX_COMPILER,
# LAUNCHER (CMAKE_CXX_COMPILER_LAUNCHER joined with |, may be empty), CONFIG (may be empty),
# SANITIZE (ON: the consumer is built with the same sanitizers as the build).
cmake_minimum_required(VERSION 3.20)

foreach(var MODE WRENCHCERT_ROOT WORK_DIR GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()
set(case_file "${WRENCHCERT_ROOT}/cases/seed/seed_force_controlled.json")
string(TIMESTAMP start "%s")

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    list(JOIN ARGV " " shown)
    message(FATAL_ERROR "failed (${rc}): ${shown}")
  endif()
endfunction()

# The consumer's settings go through an initial-cache file (-C), so that a
# launcher list ("ccache;--flag") stays one value.
set(init "${WORK_DIR}/init-cache.cmake")
file(WRITE "${init}" "set(CMAKE_CXX_COMPILER [==[${CXX_COMPILER}]==] CACHE FILEPATH \"\")\n")
if(LAUNCHER)
  string(REPLACE "|" ";" LAUNCHER "${LAUNCHER}")  # tests/CMakeLists.txt joined the list with |
  file(APPEND "${init}" "set(CMAKE_CXX_COMPILER_LAUNCHER [==[${LAUNCHER}]==] CACHE STRING \"\")\n")
endif()
if(SANITIZE)
  # The static archives were compiled with the sanitizers: so must the program be.
  file(APPEND "${init}" "set(CMAKE_CXX_FLAGS \"-fsanitize=address,undefined -fno-omit-frame-pointer\" CACHE STRING \"\")\n"
                        "set(CMAKE_EXE_LINKER_FLAGS \"-fsanitize=address,undefined\" CACHE STRING \"\")\n")
endif()
set(consumer_args -G "${GENERATOR}" -C "${init}")

if(MODE STREQUAL "find_package")
  if(NOT WRENCHCERT_BUILD)
    message(FATAL_ERROR "run_consumer.cmake: -DWRENCHCERT_BUILD=... is required for find_package")
  endif()
  set(stage "${WORK_DIR}/stage")
  set(config_args)
  if(CONFIG)
    set(config_args --config "${CONFIG}")
  endif()
  run("${CMAKE_COMMAND}" --install "${WRENCHCERT_BUILD}" --prefix "${stage}" ${config_args})

  # Exactly the public headers: include/wrenchcert/*.h and the generated version.h, nothing from src/.
  file(GLOB_RECURSE installed RELATIVE "${stage}/include" "${stage}/include/*")
  file(GLOB public RELATIVE "${WRENCHCERT_ROOT}/include" "${WRENCHCERT_ROOT}/include/wrenchcert/*.h")
  list(APPEND public wrenchcert/version.h)
  list(SORT installed)
  list(SORT public)
  list(REMOVE_DUPLICATES public)
  if(NOT installed STREQUAL public)
    message(FATAL_ERROR "installed headers differ from include/wrenchcert/*.h + version.h:\n  installed: ${installed}\n  expected:  ${public}")
  endif()
  # The umbrella header includes every other public header.
  file(READ "${stage}/include/wrenchcert/wrenchcert.h" umbrella)
  foreach(header IN LISTS public)
    if(NOT header STREQUAL "wrenchcert/wrenchcert.h")
      string(FIND "${umbrella}" "#include \"${header}\"" at)
      if(at EQUAL -1)
        message(FATAL_ERROR "include/wrenchcert/wrenchcert.h does not include ${header}")
      endif()
    endif()
  endforeach()
  # Relocatable: the package files name no path of this machine's build,
  # source or install (the prefix is computed from the files' own location).
  file(GLOB_RECURSE package_files "${stage}/*.cmake")
  if(NOT package_files)
    message(FATAL_ERROR "no CMake package files were installed under ${stage}")
  endif()
  foreach(f IN LISTS package_files)
    file(READ "${f}" text)
    foreach(path "${stage}" "${WRENCHCERT_BUILD}" "${WRENCHCERT_ROOT}")
      string(FIND "${text}" "${path}" at)
      if(NOT at EQUAL -1)
        message(FATAL_ERROR "${f} names the absolute path ${path}: the install is not relocatable")
      endif()
    endforeach()
  endforeach()
  file(RENAME "${stage}" "${WORK_DIR}/prefix")

  set(source "${WRENCHCERT_ROOT}/tests/consumer/find_package")
  list(APPEND consumer_args "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix")
  if(CONFIG)
    list(APPEND consumer_args "-DCMAKE_BUILD_TYPE=${CONFIG}")
  endif()
  set(programs seed_z core_only)
elseif(MODE STREQUAL "add_subdirectory")
  set(source "${WRENCHCERT_ROOT}/tests/consumer/add_subdirectory")
  # No CMAKE_BUILD_TYPE on purpose: the consumer checks that wrenchcert,
  # not being top-level, leaves it empty.
  list(APPEND consumer_args "-DWRENCHCERT_ROOT=${WRENCHCERT_ROOT}")
  set(programs seed_z)
else()
  message(FATAL_ERROR "run_consumer.cmake: MODE must be find_package or add_subdirectory, not '${MODE}'")
endif()

set(build "${WORK_DIR}/build")
run("${CMAKE_COMMAND}" -S "${source}" -B "${build}" ${consumer_args})
run("${CMAKE_COMMAND}" --build "${build}" --parallel 2)
foreach(program IN LISTS programs)
  run("${build}/${program}" "${case_file}")
endforeach()

string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
message(STATUS "consumer ${MODE}: configured, built and ran in ${seconds} s")
