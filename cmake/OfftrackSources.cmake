# How the project's targets are built: explicit source lists, file-by-file compilation with one
# precompiled header a library, and the -O level off the hot path (docs/architecture.md, "Build").

# Explicit source lists (no globbing at build time), with one configure-time check so that a file
# added to a directory (or one of its rooms) but not to its list is reported by name instead of as
# a link error.
#
#   offtrack_check_sources(<dir> <listed files, relative to dir...>)
function(offtrack_check_sources dir)
  file(GLOB_RECURSE present RELATIVE ${dir} ${dir}/*.cpp)
  foreach(file ${present})
    if(NOT file IN_LIST ARGN)
      message(FATAL_ERROR "${dir}/${file} is not in the source list of ${dir}/CMakeLists.txt: "
                          "add it there (sources are listed explicitly)")
    endif()
  endforeach()
endfunction()

# Each folder of the libraries and the command — a geom room, a layer — is one unity unit by default
# (OFFTRACK_UNITY_BUILD=ON): the heavy headers its files share (Eigen, Boost, toml++, CLI11, Catch2)
# are parsed and their inline code compiled once a folder, not once a file. Measured against file
# by file (CHANGELOG.md, Unreleased; the issue-17 note): a clean build takes 1.14x the CPU time of
# one unit a whole target, where file by file takes 2.36x; an edited .cpp rebuilds only its folder
# (7.8 s wall to relink the command, 7.2 s file by file). OFFTRACK_UNITY_BUILD=OFF compiles file by
# file, so that compile_commands.json lists every source for clangd and clang-tidy; CI's sanitizer
# build uses it, so that mode keeps compiling. Names at file scope must be unique within a folder.
#
#   offtrack_unity_build(<target>)
function(offtrack_unity_build target)
  if(NOT OFFTRACK_UNITY_BUILD)
    return()
  endif()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  get_target_property(sources ${target} SOURCES)
  get_target_property(dir ${target} SOURCE_DIR)
  foreach(source ${sources})
    if(source MATCHES "^\\$<" OR NOT source MATCHES "\\.cpp$")
      continue()
    endif()
    get_filename_component(folder ${source} DIRECTORY)
    if(folder STREQUAL "")
      set(folder ".")
    endif()
    string(MAKE_C_IDENTIFIER "${target}_${folder}" group)
    set_source_files_properties(${source} TARGET_DIRECTORY ${target} PROPERTIES UNITY_GROUP ${group})
  endforeach()
endfunction()

# One precompiled header for a target compiled file by file: the heavy third-party and standard
# headers most of its files include. A unity build parses them once a folder anyway, and the
# header's own compile (about 11 s a target) would cost more than it saves, so it has none. A
# precompiled header changes no result (it is the same text, parsed once).
#
#   offtrack_precompile(<target> <header...>)
function(offtrack_precompile target)
  if(NOT OFFTRACK_UNITY_BUILD)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# Code off the hot path — the readers, the composition of scenes and the command, which parse
# small files and options and arrange a few thousand drawing items — is compiled at -O1 in
# Release: about a third less compile time than -O2, and no measurable difference in run time
# (the engine, geom, and the renderer keep -O2). The results are the same to the bit at any -O
# (no -ffast-math, and ISO C++ mode allows no FP contraction): the gallery tests compare bytes.
# OFFTRACK_OFF_HOT_PATH_OPTIONS are added after the build type's flags: tools/sanitize.sh gives
# -O0, which instruments the same code with the same checks (none optimised away) in 55 % of
# the compile time of -O1 (the io unit under ASan and UBSan: 22 CPU-s instead of 40).
#
#   offtrack_off_hot_path(<target>)
set(OFFTRACK_OFF_HOT_PATH_OPTIONS "" CACHE STRING
    "Compile options added to the code off the hot path (io, compose, serve, the command)")
function(offtrack_off_hot_path target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>
                                           ${OFFTRACK_OFF_HOT_PATH_OPTIONS})
endfunction()

# The public headers of src/offtrack/<area> (and its rooms) under include/offtrack/<area>; the
# headers named in `internal` (paths relative to the area, marked "Internal:" in their first line)
# are not installed: no public header includes them.
#
#   offtrack_install_headers(<area> [INTERNAL <header...>])
function(offtrack_install_headers area)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "INTERNAL")
  set(excludes "")
  foreach(header ${arg_INTERNAL})
    string(REPLACE "." "\\." pattern "/${header}$")
    list(APPEND excludes REGEX ${pattern} EXCLUDE)
  endforeach()
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/offtrack/${area}/
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/offtrack/${area} COMPONENT dev
          FILES_MATCHING PATTERN "*.hpp" ${excludes})
endfunction()

# The include directories every library exports: src/ in the build tree (headers are included
# as "offtrack/<area>/..."), include/ of the prefix when installed, and the generated headers
# (offtrack/version.hpp).
#
#   offtrack_library_includes(<target>)
function(offtrack_library_includes target)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                              $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endfunction()
