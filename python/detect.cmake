# What the Python module needs, found for one explicit interpreter:
# Python3_EXECUTABLE if the user set it (or PYTHON_EXECUTABLE), else
# /usr/bin/python3 when it exists -- not the first python3 on PATH, which may
# be another installation without numpy (docs/python.md).  Sets
# WRENCHCERT_PYTHON_AVAILABLE (ON when pybind11, the interpreter's development
# files and numpy are all found) and WRENCHCERT_PYTHON_MISSING (what is not).
include_guard(GLOBAL)

if(NOT Python3_EXECUTABLE)
  if(PYTHON_EXECUTABLE)
    set(Python3_EXECUTABLE "${PYTHON_EXECUTABLE}" CACHE FILEPATH "Python interpreter of the wrenchcert module")
  elseif(EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the wrenchcert module")
  endif()
endif()
if(Python3_EXECUTABLE AND NOT PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE FILEPATH "Python interpreter (pybind11's name for it)")
endif()

set(WRENCHCERT_PYTHON_MISSING)
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(NOT Python3_Interpreter_FOUND)
  list(APPEND WRENCHCERT_PYTHON_MISSING "a Python 3 interpreter (python3)")
else()
  if(NOT Python3_Development.Module_FOUND)
    list(APPEND WRENCHCERT_PYTHON_MISSING "the development files of ${Python3_EXECUTABLE} (python3-dev)")
  endif()
  if(NOT Python3_NumPy_FOUND)
    list(APPEND WRENCHCERT_PYTHON_MISSING "numpy for ${Python3_EXECUTABLE} (python3-numpy)")
  endif()
endif()
# After Python3: pybind11 then builds against that interpreter (FindPython mode).
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  list(APPEND WRENCHCERT_PYTHON_MISSING "pybind11 (pybind11-dev)")
endif()

if(WRENCHCERT_PYTHON_MISSING)
  set(WRENCHCERT_PYTHON_AVAILABLE OFF)
  list(JOIN WRENCHCERT_PYTHON_MISSING ", " _missing)
  message(STATUS "wrenchcert: Python module not available (missing: ${_missing})")
  unset(_missing)
else()
  set(WRENCHCERT_PYTHON_AVAILABLE ON)
  message(STATUS "wrenchcert: Python module for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, numpy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")
endif()
