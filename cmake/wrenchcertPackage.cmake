# Packaging (included at the end of the top-level CMakeLists.txt, after the
# targets exist): the names consumers use, and when WRENCHCERT_INSTALL is ON
# the install rules, the exported targets and the package config.
#
# A consumer sees the same names whether it embeds wrenchcert with
# add_subdirectory (the aliases below) or finds an install with
# find_package (EXPORT_NAME + NAMESPACE wrenchcert::):
#   wrenchcert::core  wrenchcert::hull  wrenchcert::analysis  wrenchcert::tools
#   wrenchcert::draw  wrenchcert::wrenchcert (all layers)  wrenchcert::cli (the executable)

foreach(_layer core hull analysis tools draw)
  if(NOT TARGET wrenchcert::${_layer})
    add_library(wrenchcert::${_layer} ALIAS wrenchcert_${_layer})
  endif()
  set_target_properties(wrenchcert_${_layer} PROPERTIES EXPORT_NAME ${_layer})
endforeach()
unset(_layer)
add_executable(wrenchcert::cli ALIAS wrenchcert_cli)
set_target_properties(wrenchcert_cli PROPERTIES EXPORT_NAME cli)

if(NOT WRENCHCERT_INSTALL)
  return()
endif()

include(CMakePackageConfigHelpers)
set(WRENCHCERT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/wrenchcert
    CACHE STRING "Where wrenchcertConfig.cmake is installed (relative to the prefix)")

install(TARGETS wrenchcert_core wrenchcert_hull wrenchcert_analysis wrenchcert_tools wrenchcert_draw wrenchcert
                wrenchcert_cli
        EXPORT wrenchcertTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# (No INCLUDES DESTINATION: the layers' $<INSTALL_INTERFACE> already names it.)

# Public headers only: include/wrenchcert/ and the generated version.h.
# Internal headers live in src/ and are never installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/wrenchcert
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/wrenchcert/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wrenchcert)

install(EXPORT wrenchcertTargets
        NAMESPACE wrenchcert::
        DESTINATION ${WRENCHCERT_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/wrenchcertConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/wrenchcertConfig.cmake
                              INSTALL_DESTINATION ${WRENCHCERT_INSTALL_CMAKEDIR})
# 0.x: a minor release may change the API, so only the same major.minor is
# compatible (SameMinorVersion); from 1.0 on SameMajorVersion would suit.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/wrenchcertConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/wrenchcertConfig.cmake
              ${PROJECT_BINARY_DIR}/wrenchcertConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/wrenchcertDependencies.cmake
        DESTINATION ${WRENCHCERT_INSTALL_CMAKEDIR})
