# Every file of fuzz/regressions/TARGET/ (a former crasher, hang or runaway) is a ctest test
# fuzz.regression.TARGET.FILE: the target's LLVMFuzzerTestOneInput run once on it by
# fuzz/replay_main.cpp, built with the ordinary compiler (no libFuzzer, no clang needed). A test
# fails on a crash or exception, and on a hang through its timeout.
# Some targets read their input through LLVM's FuzzedDataProvider (a header of Debian's clang,
# fuzz/numbers.hpp). The ordinary compiler gets that one header through a folder of the build tree
# holding a link to it, never clang's whole builtin include folder; without clang, the targets
# that need it are not replayed (tools/fuzz.sh still replays them).
file(GLOB offtrack_fdp_candidates /usr/lib/llvm-*/lib/clang/*/include/fuzzer/FuzzedDataProvider.h)
set(offtrack_fdp_dir "")
if(offtrack_fdp_candidates)
  list(SORT offtrack_fdp_candidates)
  list(GET offtrack_fdp_candidates -1 offtrack_fdp)
  set(offtrack_fdp_dir ${CMAKE_BINARY_DIR}/fuzz-include)
  file(MAKE_DIRECTORY ${offtrack_fdp_dir}/fuzzer)
  file(CREATE_LINK ${offtrack_fdp} ${offtrack_fdp_dir}/fuzzer/FuzzedDataProvider.h SYMBOLIC)
endif()
file(GLOB offtrack_regression_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_LIST_DIR}/regressions/*)
foreach(dir ${offtrack_regression_dirs})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(name ${dir} NAME)
  file(GLOB inputs ${dir}/*)
  if(NOT inputs)
    continue()
  endif()
  set(target replay_${name})
  file(READ ${CMAKE_CURRENT_LIST_DIR}/${name}_fuzz.cpp fuzz_source)
  string(FIND "${fuzz_source}" "numbers.hpp" uses_numbers)
  if(NOT uses_numbers EQUAL -1 AND NOT offtrack_fdp_dir)
    message(STATUS "fuzz regressions of ${name}: not replayed by ctest (no FuzzedDataProvider.h; install clang)")
    continue()
  endif()
  add_executable(${target} ${CMAKE_CURRENT_LIST_DIR}/${name}_fuzz.cpp
                           ${CMAKE_CURRENT_LIST_DIR}/replay_main.cpp)
  target_link_libraries(${target} PRIVATE offtrack::compose offtrack::io fmt::fmt offtrack_warnings)
  if(offtrack_fdp_dir)
    target_include_directories(${target} SYSTEM PRIVATE ${offtrack_fdp_dir})
  endif()
  foreach(input ${inputs})
    get_filename_component(file ${input} NAME)
    add_test(NAME fuzz.regression.${name}.${file} COMMAND ${target} ${input})
    set_tests_properties(fuzz.regression.${name}.${file} PROPERTIES TIMEOUT 60)
  endforeach()
endforeach()
