# The Python module wrenchcert (docs/python.md): the compiled _wrenchcert
# (pybind11) and the pure-Python files, assembled as an importable package in
# ${CMAKE_BINARY_DIR}/python/wrenchcert/, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c 'import wrenchcert'
# works straight from the build tree (.ci/python does exactly that).
include(${CMAKE_CURRENT_SOURCE_DIR}/detect.cmake)
if(NOT WRENCHCERT_PYTHON_AVAILABLE)
  list(JOIN WRENCHCERT_PYTHON_MISSING ", " _missing)
  message(FATAL_ERROR "WRENCHCERT_PYTHON is ON, but the Python module needs ${_missing} "
                      "(or set Python3_EXECUTABLE to an interpreter that has them)")
endif()

# A shared object links the static layers it uses: they must be position-independent.
set_target_properties(wrenchcert_core wrenchcert_hull wrenchcert_analysis wrenchcert_tools
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(WRENCHCERT_PYTHON_PATH ${CMAKE_BINARY_DIR}/python)
set(wrenchcert_package ${WRENCHCERT_PYTHON_PATH}/wrenchcert)

pybind11_add_module(wrenchcert_python MODULE
  src/convert.cpp
  src/module.cpp
  src/tools.cpp)
set_target_properties(wrenchcert_python PROPERTIES
  OUTPUT_NAME _wrenchcert
  LIBRARY_OUTPUT_DIRECTORY ${wrenchcert_package})
target_include_directories(wrenchcert_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(wrenchcert_python PRIVATE wrenchcert_tools)
target_compile_options(wrenchcert_python PRIVATE -Wall -Wextra)

# The pure-Python part, copied next to the compiled module whenever it changes.
set(wrenchcert_python_files
  __init__.py
  __init__.pyi
  _build.py
  _errors.py
  _exact.py
  _exact.pyi
  _wrenchcert.pyi
  testing.py
  testing.pyi
  py.typed)
set(wrenchcert_python_outputs)
foreach(file ${wrenchcert_python_files})
  add_custom_command(OUTPUT ${wrenchcert_package}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/wrenchcert/${file}
                             ${wrenchcert_package}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wrenchcert/${file}
                     VERBATIM)
  list(APPEND wrenchcert_python_outputs ${wrenchcert_package}/${file})
endforeach()
add_custom_target(wrenchcert_python_files ALL DEPENDS ${wrenchcert_python_outputs})
add_dependencies(wrenchcert_python wrenchcert_python_files)

# --- Tests: pytest, run by CTest with the module's own interpreter (never
# the first python3 on PATH) and the build tree's package.
if(WRENCHCERT_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _pytest_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(_pytest_missing)
    message(WARNING "pytest not found for ${Python3_EXECUTABLE} (python3-pytest): the Python tests are not registered")
  else()
    set(wrenchcert_python_env
      "PYTHONPATH=${WRENCHCERT_PYTHON_PATH}"
      "PYTHONDONTWRITEBYTECODE=1"
      "WRENCHCERT_CLI=$<TARGET_FILE:wrenchcert_cli>"
      "WRENCHCERT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    # One CTest test per file (ctest -R python.), pytest's own report inside.
    foreach(test
        tests/test_analyze.py
        tests/test_build.py
        tests/test_exact.py
        tests/test_errors.py
        tests/test_tools.py
        tests/test_threads.py
        tests/test_testing.py
        tests/test_packaging.py
        tests/test_docs.py
        ../examples/python/test_grasp_table.py)
      get_filename_component(name ${test} NAME_WE)
      get_filename_component(dir ${CMAKE_CURRENT_SOURCE_DIR}/${test} DIRECTORY)
      string(REGEX REPLACE "^test_" "" name ${name})
      add_test(NAME python.${name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --rootdir=${dir}
                       ${CMAKE_CURRENT_SOURCE_DIR}/${test})
      set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${wrenchcert_python_env}" LABELS python TIMEOUT 600)
    endforeach()
  endif()
endif()
