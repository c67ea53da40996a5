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

# A unity build: all the files of `target` are compiled as one translation unit, so the heavy
# headers they share (Eigen, Boost.Odeint/Math, toml++, CLI11, Catch2, fmt) are parsed and their
# templates compiled once per target instead of once per file. One unit a target measured best:
# a clean build takes 11 % less CPU than two batches a target, and the targets still keep both
# cores busy (docs/architecture.md). Every file keeps its own file-scope names distinct from the
# other files' for this (a clash is a compile error, never a silent merge).
# OFFTRACK_UNITY_BUILD=OFF compiles file by file.
#
#   offtrack_unity_build(<target>)
function(offtrack_unity_build target)
  # Batch size 0: every source of the target in one unity source.
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${OFFTRACK_UNITY_BUILD}
                                             UNITY_BUILD_MODE BATCH UNITY_BUILD_BATCH_SIZE 0)
endfunction()


# Code off the hot path — the readers, the composition of scenes and the command, which parse
# small files and options and arrange a few thousand drawing items — is compiled at -O1 in
# Release: about a third less compile time than -O2, and no measurable difference in run time
# (the engine, geom, and the renderer keep -O2). The results are the same to the bit at any -O
# (no -ffast-math, and ISO C++ mode allows no FP contraction): the gallery tests compare bytes.
#
#   offtrack_off_hot_path(<target>)
function(offtrack_off_hot_path target)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
endfunction()
