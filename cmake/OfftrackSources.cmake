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
