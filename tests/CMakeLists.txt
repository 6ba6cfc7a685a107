find_package(GTest REQUIRED)
include(GoogleTest)

# Independent reference implementation (no wrenchcert code), used by the
# differential tests.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/CMakeLists.txt)
  add_subdirectory(oracle)
endif()

# Every tests/*_test.cpp goes into one GoogleTest executable; none of them
# includes CGAL, so they compile quickly.
file(GLOB WRENCHCERT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(wrenchcert_tests ${WRENCHCERT_TEST_SOURCES})
target_link_libraries(wrenchcert_tests PRIVATE wrenchcert::wrenchcert GTest::gtest GTest::gtest_main)
if(TARGET wrenchcert_oracle)
  target_link_libraries(wrenchcert_tests PRIVATE wrenchcert_oracle)
  target_compile_definitions(wrenchcert_tests PRIVATE WRENCHCERT_HAVE_ORACLE=1)
endif()
# cddlib (exact GMP) as an independent reader of the exported .ext/.ine files.
find_library(CDDGMP_LIBRARY cddgmp)
if(CDDGMP_LIBRARY)
  target_link_libraries(wrenchcert_tests PRIVATE ${CDDGMP_LIBRARY})
  target_compile_definitions(wrenchcert_tests PRIVATE WRENCHCERT_HAVE_CDDGMP=1)
endif()
target_compile_definitions(wrenchcert_tests PRIVATE
  WRENCHCERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WRENCHCERT_CLI="$<TARGET_FILE:wrenchcert_cli>")
add_dependencies(wrenchcert_tests wrenchcert_cli)
gtest_discover_tests(wrenchcert_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# Areas with their own harnesses (fuzzing, CLI scripts) add themselves here.
foreach(area fuzz cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
