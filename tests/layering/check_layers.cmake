# Dependency-direction check (docs/architecture.md#the-check).
#
#   cmake -DROOT=<tree> -P check_layers.cmake
#       scans every #include of <tree>/include/wrenchcert/*.h, <tree>/src/**
#       and <tree>/tests/core/**; prints one line per violation,
#         <file>:<line>: [<rule>] <what>
#       and fails if there is any.
#   cmake -DROOT=<tree> -DEXPECT_VIOLATIONS=<file> -P check_layers.cmake
#       succeeds if and only if the violations found are exactly the lines of
#       <file> (blank lines and lines starting with # ignored): every expected
#       violation is reported and nothing else is.  Used on the fixture tree
#       tests/layering/fixtures/ to show that each rule can fail.
#
# Rules:
#   [public-header]   a public header includes (with "...") anything but a
#                     public header include/wrenchcert/<name>.h.
#   [layer-order]     a file includes a public header of a higher layer.
#   [internal-header] a file includes an internal header ("<layer>/x.h", i.e.
#                     src/<layer>/x.h) of another layer that is not below its own.
#   [tests-core]      tests/core/** includes anything but core headers (public
#                     core headers, src/core/ headers, files of tests/core/).
#   [third-party]     CGAL, qhull, GLPK, Cairo or Eigen is included outside the
#                     layers allowed to use it, or in a public header; an
#                     internal header that includes one of them (directly or
#                     through other headers) brings it along.
#   [unknown-header]  a public header that is not in the layer table below, or
#                     a "..." include that names no known header.
#   [unknown-layer]   a file under src/ outside the layer folders.
#
# Layers, lowest first.  The umbrella header wrenchcert.h is "top": it may
# include every public header, and only the cli (a consumer of the whole
# library) may include it.
cmake_minimum_required(VERSION 3.20)

set(LAYERS core hull analysis tools draw cli)
set(RANK_core 1)
set(RANK_hull 2)
set(RANK_analysis 3)
set(RANK_tools 4)
set(RANK_draw 5)
set(RANK_cli 6)
set(RANK_top 6)

# The layer of each public header include/wrenchcert/<name>.h.  Keep it
# current: a public header missing here is itself a violation.  version.h is
# generated at configure time (it is not in the source tree).
set(PUBLIC_core rational linalg model pyramid case_io error exact_json input_limits io validate version certificate_check)
set(PUBLIC_hull polyhedron box_truncation)
set(PUBLIC_analysis stability internal_force analyze report certificate quality measures bracket)
set(PUBLIC_tools crosscheck fixtures sweep export shard batch certify merge sweep_shard)
set(PUBLIC_draw draw)
set(PUBLIC_top wrenchcert)

# Third-party libraries confined to some layers (never in a public header):
# how their headers are named, and the layers that may include them.
set(LIBS CGAL qhull GLPK Cairo Eigen)
set(LIB_CGAL_REGEX "^CGAL/")
set(LIB_CGAL_ALLOWED hull)
set(LIB_qhull_REGEX "^libqhull")
set(LIB_qhull_ALLOWED hull)
set(LIB_GLPK_REGEX "^glpk\\.h$")
set(LIB_GLPK_ALLOWED hull tools)
set(LIB_Cairo_REGEX "^cairo[-./]")
set(LIB_Cairo_ALLOWED draw)
set(LIB_Eigen_REGEX "^(unsupported/)?Eigen/")
set(LIB_Eigen_ALLOWED hull tools)

set(SOURCE_GLOBS *.h *.hpp *.inl *.cpp *.cc)
# Includes of the project itself, whether spelled "..." or <...>.
list(JOIN LAYERS "|" layer_alternatives)
set(PROJECT_REGEX "^(wrenchcert|${layer_alternatives})/")

if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_layers.cmake: pass -DROOT=<source tree>")
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)
if(NOT IS_DIRECTORY "${ROOT}/src")
  message(FATAL_ERROR "check_layers.cmake: ${ROOT}/src is not a directory")
endif()

set(VIOLATIONS "")
macro(violation file line rule text)
  list(APPEND VIOLATIONS "${file}:${line}: [${rule}] ${text}")
endmacro()

function(public_layer name out)
  set(result "")
  foreach(l IN LISTS LAYERS ITEMS top)
    if(DEFINED PUBLIC_${l} AND name IN_LIST PUBLIC_${l})
      set(result ${l})
    endif()
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# --- the files and their layers -------------------------------------------
set(FILES "")
file(GLOB_RECURSE found LIST_DIRECTORIES false RELATIVE "${ROOT}" "${ROOT}/include/*")
foreach(f IN LISTS found)
  if(f MATCHES "\\.(h|hpp|inl)$")
    list(APPEND FILES "${f}")
  endif()
endforeach()
foreach(dir src tests/core)
  set(globs "")
  foreach(g IN LISTS SOURCE_GLOBS)
    list(APPEND globs "${ROOT}/${dir}/${g}")
  endforeach()
  file(GLOB_RECURSE found LIST_DIRECTORIES false RELATIVE "${ROOT}" ${globs})
  list(APPEND FILES ${found})
endforeach()
list(SORT FILES)

# Classify a tree-relative path: KIND is public, internal, testcore or
# unknown; LAYER its layer ("" if unknown).
function(classify rel kind_out layer_out)
  set(kind unknown)
  set(layer "")
  if(rel MATCHES "^include/wrenchcert/([^/]+)\\.h$")
    set(kind public)
    public_layer("${CMAKE_MATCH_1}" layer)
  elseif(rel MATCHES "^src/([^/]+)/")
    if(CMAKE_MATCH_1 IN_LIST LAYERS)
      set(kind internal)
      set(layer ${CMAKE_MATCH_1})
    endif()
  elseif(rel MATCHES "^tests/core/")
    set(kind testcore)
    set(layer core)
  endif()
  set(${kind_out} ${kind} PARENT_SCOPE)
  set(${layer_out} "${layer}" PARENT_SCOPE)
endfunction()

# Where a "..." include from file `from` leads: sets KIND/LAYER as classify
# does and TARGET to the tree-relative path it names.
function(resolve from inc kind_out layer_out target_out)
  set(kind unknown)
  set(layer "")
  set(target "")
  if(inc MATCHES "^wrenchcert/")
    set(target "include/${inc}")
    classify("${target}" kind layer)
  elseif(inc MATCHES "^([^/]+)/" AND CMAKE_MATCH_1 IN_LIST LAYERS)
    set(target "src/${inc}")
    set(kind internal)
    set(layer ${CMAKE_MATCH_1})
  else()
    get_filename_component(dir "${ROOT}/${from}" DIRECTORY)
    get_filename_component(abs "${inc}" ABSOLUTE BASE_DIR "${dir}")
    if(EXISTS "${abs}")
      file(RELATIVE_PATH target "${ROOT}" "${abs}")
      if(NOT target MATCHES "^\\.\\./")
        classify("${target}" kind layer)
      endif()
    endif()
  endif()
  set(${kind_out} ${kind} PARENT_SCOPE)
  set(${layer_out} "${layer}" PARENT_SCOPE)
  set(${target_out} "${target}" PARENT_SCOPE)
endfunction()

# --- pass 1: read every file's #include lines -----------------------------
# For each file: INCS_<id> = list of "<line>|<delimiter>|<path>".
foreach(f IN LISTS FILES)
  string(MAKE_C_IDENTIFIER "${f}" id)
  file(READ "${ROOT}/${f}" text)
  # One list element per line: neutralise the characters CMake lists treat
  # specially before splitting at newlines.
  string(REPLACE "\\" "/" text "${text}")
  string(REPLACE ";" "," text "${text}")
  string(REPLACE "[" "(" text "${text}")
  string(REPLACE "]" ")" text "${text}")
  string(REPLACE "\n" ";" text "${text}")
  set(incs "")
  set(n 0)
  foreach(l IN LISTS text)
    math(EXPR n "${n} + 1")
    if(l MATCHES "^[ \t]*#[ \t]*include[ \t]*([<\"])([^>\"]+)[>\"]")
      list(APPEND incs "${n}|${CMAKE_MATCH_1}|${CMAKE_MATCH_2}")
    endif()
  endforeach()
  set(INCS_${id} "${incs}")
endforeach()

function(library_of inc out)
  set(result "")
  foreach(lib IN LISTS LIBS)
    if(inc MATCHES "${LIB_${lib}_REGEX}")
      set(result ${lib})
    endif()
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# --- the confined libraries each internal header brings along, directly or
# through other internal headers (public headers may include none: checked
# directly) ---------------------------------------------------------------
foreach(f IN LISTS FILES)
  string(MAKE_C_IDENTIFIER "${f}" id)
  set(BRINGS_${id} "")
  foreach(entry IN LISTS INCS_${id})
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 2 inc)
    library_of("${inc}" lib)
    if(lib)
      list(APPEND BRINGS_${id} ${lib})
    endif()
  endforeach()
endforeach()
set(changed TRUE)
while(changed)
  set(changed FALSE)
  foreach(f IN LISTS FILES)
    string(MAKE_C_IDENTIFIER "${f}" id)
    foreach(entry IN LISTS INCS_${id})
      string(REPLACE "|" ";" parts "${entry}")
      list(GET parts 1 delim)
      list(GET parts 2 inc)
      if(delim STREQUAL "\"" OR inc MATCHES "${PROJECT_REGEX}")
        resolve("${f}" "${inc}" kind layer target)
        if(NOT kind STREQUAL "public" AND target IN_LIST FILES)
          string(MAKE_C_IDENTIFIER "${target}" tid)
          foreach(lib IN LISTS BRINGS_${tid})
            if(NOT lib IN_LIST BRINGS_${id})
              list(APPEND BRINGS_${id} ${lib})
              set(changed TRUE)
            endif()
          endforeach()
        endif()
      endif()
    endforeach()
  endforeach()
endwhile()

function(allowed_text lib out)
  set(dirs "")
  foreach(l IN LISTS LIB_${lib}_ALLOWED)
    list(APPEND dirs "src/${l}")
  endforeach()
  list(JOIN dirs ", " text)
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# --- pass 2: the rules ----------------------------------------------------
foreach(f IN LISTS FILES)
  string(MAKE_C_IDENTIFIER "${f}" id)
  classify("${f}" fkind flayer)
  if(f MATCHES "^include/" AND NOT fkind STREQUAL "public")
    violation("${f}" 1 unknown-header "public headers are include/wrenchcert/<name>.h")
    continue()
  endif()
  if(fkind STREQUAL "public" AND NOT flayer)
    violation("${f}" 1 unknown-header "public header not in the layer table of tests/layering/check_layers.cmake")
  endif()
  if(fkind STREQUAL "unknown")
    violation("${f}" 1 unknown-layer "not in a layer folder (src/{core,hull,analysis,tools,draw,cli})")
    continue()
  endif()
  set(fdesc "${flayer}")
  if(fkind STREQUAL "public")
    set(fdesc "public ${flayer}")
  endif()

  foreach(entry IN LISTS INCS_${id})
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 line)
    list(GET parts 1 delim)
    list(GET parts 2 inc)
    if(delim STREQUAL "<")
      set(shown "<${inc}>")
    else()
      set(shown "\"${inc}\"")
    endif()

    # Third-party libraries, in either spelling.
    library_of("${inc}" lib)
    if(lib)
      allowed_text(${lib} where)
      if(fkind STREQUAL "public")
        violation("${f}" ${line} third-party "public header includes ${shown} (${lib}), and ${lib} is never in a public header")
      elseif(NOT flayer IN_LIST LIB_${lib}_ALLOWED OR fkind STREQUAL "testcore")
        violation("${f}" ${line} third-party "${shown} (${lib}) in layer ${flayer}, but ${lib} is allowed only in ${where}")
      endif()
      continue()
    endif()
    if(delim STREQUAL "<" AND NOT inc MATCHES "${PROJECT_REGEX}")
      continue()  # the standard library and the unconfined dependencies
    endif()

    resolve("${f}" "${inc}" tkind tlayer target)

    # Headers that bring a confined library along.
    if(NOT fkind STREQUAL "public" AND NOT tkind STREQUAL "public" AND target IN_LIST FILES)
      string(MAKE_C_IDENTIFIER "${target}" tid)
      foreach(lib IN LISTS BRINGS_${tid})
        if(NOT flayer IN_LIST LIB_${lib}_ALLOWED OR fkind STREQUAL "testcore")
          allowed_text(${lib} where)
          violation("${f}" ${line} third-party "${shown} brings in ${lib} in layer ${flayer}, but ${lib} is allowed only in ${where}")
        endif()
      endforeach()
    endif()

    if(fkind STREQUAL "public")
      if(NOT tkind STREQUAL "public")
        violation("${f}" ${line} public-header "public header includes ${shown}, which is not a public header (include/wrenchcert/)")
      elseif(NOT tlayer)
        violation("${f}" ${line} unknown-header "${shown} is not in the layer table of tests/layering/check_layers.cmake")
      elseif(flayer AND RANK_${tlayer} GREATER RANK_${flayer})
        violation("${f}" ${line} layer-order "${fdesc} header includes ${shown} of higher layer ${tlayer}")
      endif()
    elseif(fkind STREQUAL "testcore")
      if(NOT tlayer STREQUAL "core")
        if(tlayer)
          violation("${f}" ${line} tests-core "tests/core includes ${shown} of layer ${tlayer}, but tests/core may include only core")
        else()
          violation("${f}" ${line} tests-core "tests/core includes ${shown}, which is no core header (tests/core may include only core)")
        endif()
      endif()
    elseif(tkind STREQUAL "unknown" OR NOT tlayer)
      if(inc MATCHES "^wrenchcert/")
        violation("${f}" ${line} unknown-header "${shown} is not in the layer table of tests/layering/check_layers.cmake")
      else()
        violation("${f}" ${line} unknown-header "${shown} names no header of the tree (use \"wrenchcert/x.h\" or \"<layer>/x.h\")")
      endif()
    elseif(tkind STREQUAL "internal")
      if(NOT tlayer STREQUAL flayer AND NOT RANK_${tlayer} LESS RANK_${flayer})
        violation("${f}" ${line} internal-header "${flayer} file includes internal header ${shown} of layer ${tlayer}, which is not below ${flayer}")
      endif()
    elseif(flayer AND RANK_${tlayer} GREATER RANK_${flayer})
      violation("${f}" ${line} layer-order "${fdesc} file includes ${shown} of higher layer ${tlayer}")
    endif()
  endforeach()
endforeach()

# --- verdict ----------------------------------------------------------------
list(LENGTH FILES nfiles)
list(LENGTH VIOLATIONS nviol)
if(DEFINED EXPECT_VIOLATIONS)
  file(STRINGS "${EXPECT_VIOLATIONS}" expected_lines)
  set(expected "")
  foreach(l IN LISTS expected_lines)
    if(NOT l STREQUAL "" AND NOT l MATCHES "^#")
      list(APPEND expected "${l}")
    endif()
  endforeach()
  set(bad 0)
  foreach(v IN LISTS expected)
    if(NOT v IN_LIST VIOLATIONS)
      message(NOTICE "missing (expected, not reported): ${v}")
      math(EXPR bad "${bad} + 1")
    endif()
  endforeach()
  foreach(v IN LISTS VIOLATIONS)
    if(NOT v IN_LIST expected)
      message(NOTICE "unexpected (reported, not expected): ${v}")
      math(EXPR bad "${bad} + 1")
    endif()
  endforeach()
  list(LENGTH expected nexp)
  if(bad GREATER 0)
    message(FATAL_ERROR "layering: ${bad} difference(s) from ${EXPECT_VIOLATIONS}")
  endif()
  message(NOTICE "layering: ${nfiles} files, the ${nexp} expected violations reported and no other")
  return()
endif()

foreach(v IN LISTS VIOLATIONS)
  message(NOTICE "${v}")
endforeach()
if(nviol GREATER 0)
  message(FATAL_ERROR "layering: ${nviol} violation(s) of the layer rules (docs/architecture.md#the-check)")
endif()
message(NOTICE "layering: ${nfiles} files, no violation")
