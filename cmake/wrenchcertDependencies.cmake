# The third-party libraries wrenchcert builds against, found once and named
# by imported targets.  Included by the top-level CMakeLists.txt (building
# wrenchcert) and by the installed wrenchcertConfig.cmake (a consumer's
# find_package), so the exported link interface holds target names that are
# re-resolved on the consumer's machine, never this machine's library paths.
#
#   nlohmann_json, GMP + gmpxx   public: the public headers include them.
#   CGAL, qhull_r, GLPK, Cairo   private to their layers, but the layers are
#                                static archives, so a consumer's link needs
#                                them too.
#   Eigen3, CLI11                header-only and private: building only.
#
# Set WRENCHCERT_DEPENDENCIES_FOR_CONSUMER before including it from a package
# config: a missing library then makes find_package(wrenchcert) fail with a
# reason, rather than stopping the consumer's configure with a fatal error.
# No include_guard: imported targets are directory-scoped, so a consumer's
# find_package in a sibling directory must create them again (the
# `if(NOT TARGET ...)` guards keep repeated inclusion harmless).

include(CMakeFindDependencyMacro)

if(WRENCHCERT_DEPENDENCIES_FOR_CONSUMER)
  set(_wrenchcert_imported_scope)
else()
  # Visible to a parent project that embeds wrenchcert with add_subdirectory.
  set(_wrenchcert_imported_scope GLOBAL)
endif()

# A missing dependency: a fatal error when building wrenchcert, "not found"
# (with the reason) in a consumer's find_package.  A macro, so that return()
# leaves this file.
macro(_wrenchcert_missing what)
  if(WRENCHCERT_DEPENDENCIES_FOR_CONSUMER)
    set(wrenchcert_NOT_FOUND_MESSAGE "wrenchcert needs ${what}")
    set(wrenchcert_FOUND FALSE)
    return()
  else()
    message(FATAL_ERROR "wrenchcert needs ${what}")
  endif()
endmacro()

macro(_wrenchcert_find_package)
  if(WRENCHCERT_DEPENDENCIES_FOR_CONSUMER)
    find_dependency(${ARGV})  # returns from this file when not found
  else()
    find_package(${ARGV} REQUIRED)
  endif()
endmacro()

# wrenchcert::internal_<name>: the library `libname` with the include
# directory holding `header`.  The cache variables keep their historical
# names (GMP_LIBRARY, GLPK_INCLUDE_DIR, ...): bench/ reads them.
macro(_wrenchcert_import_library name library_var libname include_var header package)
  if(NOT TARGET wrenchcert::internal_${name})
    find_library(${library_var} ${libname})
    find_path(${include_var} ${header})
    if(NOT ${library_var} OR NOT ${include_var})
      _wrenchcert_missing("lib${libname} and ${header} (Debian: apt-get install ${package})")
    endif()
    add_library(wrenchcert::internal_${name} UNKNOWN IMPORTED ${_wrenchcert_imported_scope})
    set_target_properties(wrenchcert::internal_${name} PROPERTIES
      IMPORTED_LOCATION "${${library_var}}"
      INTERFACE_INCLUDE_DIRECTORIES "${${include_var}}")
  endif()
endmacro()

# --- public
_wrenchcert_find_package(nlohmann_json 3.10)
_wrenchcert_import_library(gmp GMP_LIBRARY gmp GMP_INCLUDE_DIR gmp.h libgmp-dev)
_wrenchcert_import_library(gmpxx GMPXX_LIBRARY gmpxx GMPXX_INCLUDE_DIR gmpxx.h libgmp-dev)
set_property(TARGET wrenchcert::internal_gmpxx PROPERTY INTERFACE_LINK_LIBRARIES wrenchcert::internal_gmp)

# --- private, needed at link time
_wrenchcert_find_package(CGAL)
# GLPK proposes LP bases and separators that are verified exactly (src/hull/float_guidance.cpp)
# and runs the seed's float LPs that crosscheck judges (src/tools/seed_float_lp.cpp).
_wrenchcert_import_library(glpk GLPK_LIBRARY glpk GLPK_INCLUDE_DIR glpk.h libglpk-dev)
# qhull (reentrant) proposes candidate facets that are then verified exactly (src/hull/filtered_hull.cpp).
_wrenchcert_import_library(qhull_r QHULL_R_LIBRARY qhull_r QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h libqhull-dev)
# Cairo draws the pictures (src/draw/).  pkg-config knows where it lives.
if(NOT TARGET wrenchcert::internal_cairo)
  _wrenchcert_find_package(PkgConfig)
  pkg_check_modules(WRENCHCERT_CAIRO QUIET IMPORTED_TARGET ${_wrenchcert_imported_scope} cairo)
  if(NOT WRENCHCERT_CAIRO_FOUND)
    _wrenchcert_missing("cairo, found through pkg-config (Debian: apt-get install libcairo2-dev)")
  endif()
  add_library(wrenchcert::internal_cairo INTERFACE IMPORTED ${_wrenchcert_imported_scope})
  set_property(TARGET wrenchcert::internal_cairo PROPERTY INTERFACE_LINK_LIBRARIES PkgConfig::WRENCHCERT_CAIRO)
endif()

# --- building only
if(NOT WRENCHCERT_DEPENDENCIES_FOR_CONSUMER)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(CLI11 REQUIRED)
endif()

unset(_wrenchcert_imported_scope)
