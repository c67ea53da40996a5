# Every file of fuzz/regressions/TARGET/ (a former crasher, hang or runaway) is a ctest test
# fuzz.regression.TARGET.FILE: the target's LLVMFuzzerTestOneInput run once on it by
# fuzz/replay_main.cpp, built with the ordinary compiler (no libFuzzer, no clang needed). A test
# fails on a crash or exception, and on a hang through its timeout.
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
  add_executable(${target} ${CMAKE_CURRENT_LIST_DIR}/${name}_fuzz.cpp
                           ${CMAKE_CURRENT_LIST_DIR}/replay_main.cpp)
  target_link_libraries(${target} PRIVATE offtrack::compose offtrack::io fmt::fmt offtrack_warnings)
  foreach(input ${inputs})
    get_filename_component(file ${input} NAME)
    add_test(NAME fuzz.regression.${name}.${file} COMMAND ${target} ${input})
    set_tests_properties(fuzz.regression.${name}.${file} PROPERTIES TIMEOUT 60)
  endforeach()
endforeach()
