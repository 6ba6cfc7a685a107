# Independent exact oracle for the wrenchcert tests (shares no code with
# wrenchcert).  Included from the top level with add_subdirectory(tests/oracle);
# also usable standalone (see /tmp/oraclebuild for a throwaway driver).
cmake_minimum_required(VERSION 3.16)

find_path(CDD_INCLUDE cddlib/cdd.h REQUIRED)
find_library(CDDGMP_LIB cddgmp REQUIRED)
find_library(GMPXX_LIB gmpxx REQUIRED)
find_library(GMP_LIB gmp REQUIRED)

add_library(wrenchcert_oracle STATIC oracle.cpp oracle.h)
target_compile_features(wrenchcert_oracle PUBLIC cxx_std_17)
target_include_directories(wrenchcert_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(wrenchcert_oracle PRIVATE ${CDD_INCLUDE})
# cddlib's exact mode: mytype = mpq_t.  PRIVATE: only oracle.cpp sees cdd.
target_compile_definitions(wrenchcert_oracle PRIVATE GMPRATIONAL)
target_link_libraries(wrenchcert_oracle PUBLIC ${GMPXX_LIB} ${GMP_LIB} PRIVATE ${CDDGMP_LIB})

if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)
add_executable(oracle_selftest oracle_selftest.cpp)
target_link_libraries(oracle_selftest PRIVATE wrenchcert_oracle GTest::gtest_main)
gtest_discover_tests(oracle_selftest DISCOVERY_TIMEOUT 60)
