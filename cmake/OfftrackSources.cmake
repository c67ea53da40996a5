# Explicit source lists (no globbing at build time), with one configure-time check so that a file
# added to a directory but not to its list is reported by name instead of as a link error.
#
#   offtrack_check_sources(<dir> <listed files...>)
function(offtrack_check_sources dir)
  file(GLOB present RELATIVE ${dir} ${dir}/*.cpp)
  foreach(file ${present})
    if(NOT file IN_LIST ARGN)
      message(FATAL_ERROR "${dir}/${file} is not in the source list of ${dir}/CMakeLists.txt: "
                          "add it there (sources are listed explicitly)")
    endif()
  endforeach()
endfunction()

# A unity build: the files of `target` are compiled together, `batch` at a time, so the heavy
# headers they share (Eigen, Boost.Odeint/Math, toml++, Catch2, fmt) are parsed once per batch
# instead of once per file. Batches keep both cores busy and keep an incremental rebuild small.
# Every file keeps its own anonymous namespace names distinct from its neighbours' for this
# (a clash is a compile error, never a silent merge). OFFTRACK_UNITY_BUILD=OFF compiles file by file.
#
#   offtrack_unity_build(<target> <batch size>)
function(offtrack_unity_build target batch)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${OFFTRACK_UNITY_BUILD}
                                             UNITY_BUILD_MODE BATCH UNITY_BUILD_BATCH_SIZE ${batch})
endfunction()

# Precompiled headers: the headers nearly every file of the libraries, the command and the
# benchmarks includes — Eigen/Core (through geom/vec.hpp), fmt and the standard library, about
# 3 CPU-s of parsing per translation unit — are compiled once, in the target offtrack_pch, and
# every other target reuses that header (it never changes what a file means: each file still
# includes what it uses). The command adds CLI11 in a header of its own (offtrack_cli_pch).
# OFFTRACK_PRECOMPILED_HEADERS=OFF parses them in every file.
#
#   offtrack_precompiled_headers(<target> [FROM <pch target>])
set(OFFTRACK_PCH_HEADERS
    <Eigen/Core> <fmt/format.h> <algorithm> <array> <cmath> <cstddef> <functional> <limits> <map>
    <memory> <optional> <stdexcept> <string> <string_view> <utility> <variant> <vector>)
function(offtrack_add_pch name)
  cmake_parse_arguments(PARSE_ARGV 1 pch "" "" "HEADERS;LIBS")
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/${name}.cpp
       CONTENT "// Empty: compiling it builds the precompiled header ${name} (cmake/OfftrackSources.cmake).\n")
  add_library(${name} OBJECT ${CMAKE_BINARY_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${pch_LIBS} offtrack_compile_options)
  target_precompile_headers(${name} PRIVATE ${pch_HEADERS})
endfunction()
function(offtrack_precompiled_headers target)
  cmake_parse_arguments(PARSE_ARGV 1 use "" "FROM" "")
  if(NOT use_FROM)
    set(use_FROM offtrack_pch)
  endif()
  if(OFFTRACK_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} REUSE_FROM ${use_FROM})
  endif()
endfunction()
