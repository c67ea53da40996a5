# Benchmarks print figures; they are never tests and never fail on time.
set(OFFTRACK_BENCH_SOURCES
    back_in_bench.cpp
    bicycle_bench.cpp
    design_bench.cpp
    live_bench.cpp
    memory_bench.cpp
    plan_bench.cpp
    render_bench.cpp
    swept_bench.cpp
    trace_bench.cpp
    turnaround_bench.cpp)
offtrack_check_sources(${CMAKE_CURRENT_SOURCE_DIR} ${OFFTRACK_BENCH_SOURCES})
foreach(src ${OFFTRACK_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE offtrack::geom offtrack::io fmt::fmt offtrack_warnings)
  if(TARGET offtrack::render)
    target_link_libraries(${name} PRIVATE offtrack::render offtrack::compose)
  endif()
  if(name STREQUAL "render_bench")
    # The plain Cairo baseline needs Cairo and FreeType themselves (the library keeps them
    # private) and the fonts the backend uses.
    target_link_libraries(${name} PRIVATE PkgConfig::CAIRO PkgConfig::FREETYPE)
    target_compile_definitions(${name} PRIVATE OFFTRACK_FONT_DIR="${OFFTRACK_FONT_DIR}")
  endif()
  target_compile_definitions(${name} PRIVATE OFFTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(name STREQUAL "memory_bench")
    # It runs the command itself, as a user does.
    add_dependencies(${name} offtrack)
    target_compile_definitions(${name} PRIVATE OFFTRACK_EXE="$<TARGET_FILE:offtrack>")
  endif()
endforeach()
