# A consumer of an installed wrenchcert (driven by tests/consumer/run_consumer.cmake).
cmake_minimum_required(VERSION 3.20)
project(wrenchcert_consumer_find_package LANGUAGES CXX)

find_package(wrenchcert 0.1 REQUIRED)

foreach(target core hull analysis tools draw wrenchcert cli)
  if(NOT TARGET wrenchcert::${target})
    message(FATAL_ERROR "the wrenchcert package does not define wrenchcert::${target}")
  endif()
endforeach()

add_executable(seed_z ../seed_z.cpp)
target_link_libraries(seed_z PRIVATE wrenchcert::wrenchcert)
target_compile_definitions(seed_z PRIVATE SEED_Z_UMBRELLA WRENCHCERT_EXPECTED_VERSION="${wrenchcert_VERSION}")

add_executable(core_only ../core_only.cpp)
target_link_libraries(core_only PRIVATE wrenchcert::core)
