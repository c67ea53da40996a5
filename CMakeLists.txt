cmake_minimum_required(VERSION 3.25)
project(offtrack VERSION 0.1.0 DESCRIPTION "Vehicle offtracking and swept-path turning templates"
        LANGUAGES CXX)

set(OFFTRACK_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(OFFTRACK_WERROR "Treat warnings as errors" OFF)
option(OFFTRACK_BUILD_TESTS "Build the tests" ${OFFTRACK_IS_TOP_LEVEL})
# The benchmarks (bench/) print tables for the issue notes; a user's build does not need them, and
# CI builds them (.ci/run) so they keep compiling.
option(OFFTRACK_BUILD_BENCH "Build the benchmarks" OFF)
option(OFFTRACK_UNITY_BUILD "Compile each folder's files together as one unit (a geom room, a layer,
       a test suite); OFF compiles file by file (cmake/OfftrackSources.cmake)" ON)
# `offtrack serve` (cpp-httplib). OFF leaves the server out of the command (tools/sanitize.sh ci:
# its suite, serve.api.*, is not in the sanitizer subset, so instrumenting it would be wasted).
option(OFFTRACK_SERVE "Build `offtrack serve` (the local server and its page's tests)" ON)
option(OFFTRACK_FUZZ "Build the libFuzzer targets in fuzz/ (clang; see tools/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache, when it is installed (never required): a rebuild of unchanged files is a cache hit. The
# sloppiness lets it cache the precompiled headers' users.
find_program(OFFTRACK_CCACHE ccache)
if(OFFTRACK_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      ${OFFTRACK_CCACHE})
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# ---- dependencies: Debian packages only --------------------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Odeint, Boost.Math
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-pdf cairo-svg cairo-png)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)  # LandXML alignments (io)
find_package(nlohmann_json 3.10 REQUIRED)  # GeoJSON plans (io)

include(GNUInstallDirs)
include(cmake/OfftrackSources.cmake)

# Release is -O2 here, where CMake's default is -O3: -O3 costs about 18 % more compile time in
# the engine and buys no speed (bench/: the same figures to within noise), and the results are
# the same to the bit either way (no -ffast-math, and ISO C++ mode allows no FP contraction),
# which the gallery tests check byte for byte. Release flags the user set are left alone, and the
# cache is not touched (this sets the variable for this project's directories only).
if(CMAKE_CXX_FLAGS_RELEASE STREQUAL "-O3 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
endif()

# The executables are linked by gold (binutils, installed beside ld with g++) when the compiler
# accepts it and no linker was chosen: it links the test suites and the command in a third of
# ld.bfd's CPU time (test_cli: 0.19 s against 0.58 s; under the sanitizers 0.5 s against 1.0 s).
include(CheckLinkerFlag)
check_linker_flag(CXX -fuse-ld=gold OFFTRACK_LINKER_GOLD)
if(OFFTRACK_LINKER_GOLD AND NOT CMAKE_EXE_LINKER_FLAGS MATCHES "-fuse-ld=")
  add_link_options(-fuse-ld=gold)
endif()

# Warnings are applied privately to our own targets only (libraries link it as
# $<BUILD_INTERFACE:offtrack_warnings>, so it never reaches the exported targets).
add_library(offtrack_warnings INTERFACE)
target_compile_options(offtrack_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   $<$<BOOL:${OFFTRACK_WERROR}>:-Werror>)

# Where the data files live (used by the CLI for defaults and by tests).
set(OFFTRACK_SOURCE_DIR ${PROJECT_SOURCE_DIR})
# Where the installed data (styles/, templates/) goes, relative to the install prefix; the
# installed `offtrack` finds it from its own location (bin/../share/offtrack).
set(OFFTRACK_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/offtrack)
# The fonts the Cairo backend loads (Debian fonts-dejavu-core).
set(OFFTRACK_FONT_DIR /usr/share/fonts/truetype/dejavu CACHE PATH "Directory of the DejaVu fonts")

# <offtrack/version.hpp> for library users and the command (every library exports its folder).
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/offtrack/version.hpp @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/include/offtrack/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/offtrack COMPONENT dev)

add_subdirectory(src/offtrack/base)
add_subdirectory(src/offtrack/geom)
add_subdirectory(src/offtrack/io)
add_subdirectory(src/offtrack/render)
add_subdirectory(src/offtrack/compose)
if(OFFTRACK_SERVE)
  add_subdirectory(src/offtrack/serve)
endif()
add_subdirectory(src/offtrack/cli)

if(OFFTRACK_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2.13 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
  include(fuzz/replay.cmake)
endif()
if(OFFTRACK_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/OfftrackInstall.cmake)
if(OFFTRACK_FUZZ)
  add_subdirectory(fuzz)
endif()
