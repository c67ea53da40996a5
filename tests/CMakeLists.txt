# Every TEST_CASE is a CTest test (Catch2 v2 catch_discover_tests). Test names carry their area
# prefix (geom.*, io.*, cli.*, render.*), so `ctest -R '^geom\.'` runs one area.
# Everything the suites share: Catch2, warnings, the source and binary paths, and one precompiled
# header (Catch2, Eigen/Core, nlohmann-json, the standard headers most tests use) that every suite
# reuses.
# The CLI tests read the command's JSON with nlohmann-json (Debian nlohmann-json3-dev, tests only)
# and compare it with the library's results for the same input.
find_package(nlohmann_json 3 REQUIRED)
# The python the tests run (Debian's, which has ezdxf, shapely and selenium, before any other),
# and a PATH with its folder first for the tests that call plain `python3` (the bad table's
# setups, the suites' helper scripts and their probes for shapely): a `python3` shim earlier on
# the user's PATH is then not what they run (pyenv's takes 0.5 s a start, 50 bad-table setups).
find_program(OFFTRACK_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(OFFTRACK_PYTHON3 NAMES python3)
set(offtrack_test_environment "")
if(OFFTRACK_PYTHON3)
  get_filename_component(offtrack_python_dir ${OFFTRACK_PYTHON3} DIRECTORY)
  set(offtrack_test_environment ENVIRONMENT_MODIFICATION
                                "PATH=path_list_prepend:${offtrack_python_dir}")
endif()
add_library(offtrack_test_common INTERFACE)
target_link_libraries(offtrack_test_common INTERFACE Catch2::Catch2 Eigen3::Eigen
                                                     nlohmann_json::nlohmann_json offtrack_warnings)
target_include_directories(offtrack_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
                                                          ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(offtrack_test_common INTERFACE
  OFFTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  $<$<TARGET_EXISTS:offtrack>:OFFTRACK_BINARY="$<TARGET_FILE:offtrack>">)

# The suites' own code (the cases and their oracles) is compiled at -O1 in
# Release: it is mostly Catch2's assertion templates, -O1 takes about a fifth off its compile time,
# and the code under test keeps the build type's flags. Not -O0: the oracles use Eigen, which
# runs up to 50 times slower unoptimised (measured: the raster-oracle cases took minutes).
target_compile_options(offtrack_test_common INTERFACE $<$<CONFIG:Release>:-O1>)
# The sanitizer build (tools/sanitize.sh) checks the suites' own code (their cases and oracles)
# with AddressSanitizer like the code under test — they share allocations, and a suite compiled
# without it freed Eigen storage the instrumented libraries had allocated ("bad-free") — but not
# with UBSan, which took a third of their compile time for checks of code that is not Offtrack's.
option(OFFTRACK_TESTS_WITHOUT_UBSAN "compile the test suites' own code without -fsanitize=undefined"
       OFF)
if(OFFTRACK_TESTS_WITHOUT_UBSAN)
  target_compile_options(offtrack_test_common INTERFACE -fno-sanitize=undefined)
endif()
add_library(offtrack_catch_main OBJECT catch_main.cpp)
target_link_libraries(offtrack_catch_main PUBLIC offtrack_test_common)
# Catch2's runner (the framework's implementation, not code under test) at -O0: 14 CPU-s instead
# of 20 at -O1; it only registers, filters and reports the cases. The sanitizer build
# (RelWithDebInfo, tools/sanitize.sh) too: there it is 21 CPU-s at -O1.
# (A source property: it comes after the suites' -O1 on the command line.)
set_source_files_properties(catch_main.cpp PROPERTIES
                            COMPILE_OPTIONS $<$<CONFIG:Release,RelWithDebInfo>:-O0>)
# The precompiled header has a target of its own (catch_main.cpp defines CATCH_CONFIG_MAIN before
# including Catch2, so it cannot use it); pch.cpp is empty.
add_library(offtrack_test_pch OBJECT pch.cpp)
target_link_libraries(offtrack_test_pch PUBLIC offtrack_test_common)
target_precompile_headers(offtrack_test_pch PRIVATE
  <catch2/catch.hpp> <Eigen/Core> <nlohmann/json.hpp> <algorithm> <cmath> <filesystem> <fstream>
  <functional> <sstream> <string> <vector>)

# tests/<area>/*.cpp -> test_<area>: offtrack_add_test_suite(AREA [RUNS_COMMAND] SOURCES ...
# LIBS ...). The suites compile file by file in either build mode, on the shared precompiled
# header: each test file keeps its own helpers and using-declarations (one unity unit a suite would
# make every file's anonymous helpers and `using` reach the others). RUNS_COMMAND: the suite runs
# the `offtrack` binary (OFFTRACK_BINARY), so building it builds the command first. Only those
# suites wait for the command: the others compile while the command's last units do (the build
# generators order a target's objects after the targets it depends on).
#
# OFFTRACK_UNITY_TESTS=ON (tools/sanitize.sh) compiles each suite as one unit instead, the unit
# test_AREA_N.cpp generated in the build tree (offtrack_unity_test_source, at most 19 files a unit):
# a third of the CPU time of file by file, where the instrumented suites took 40 % of the
# sanitizer build. Each file keeps
# its own helpers and using-declarations there too (each is included inside a namespace of its
# own, after every header any of them includes), and a failing check still names its file and
# line (__FILE__ is the included file's path).
option(OFFTRACK_UNITY_TESTS "Compile each test suite as one unit (each file in a namespace)" OFF)

# Writes FILE: every #include line of SOURCES (paths relative to this folder; their own folder is
# on the suite's include path) in first-seen order, then each source included inside a namespace
# offtrack_unity_N of its own, but for the files whose cases live in the namespace under test (a
# line `namespace offtrack...` at file scope; such a file keeps its helpers in that namespace's
# anonymous one and has no file-scope using-directive). Reconfigures when a source changes.
function(offtrack_unity_test_source file)
  set(includes "")
  set(bodies "")
  set(n 0)
  foreach(source ${ARGN})
    set(path ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
    file(STRINGS ${path} lines REGEX "^[ \t]*#[ \t]*include[ \t]")
    list(APPEND includes ${lines})
    file(STRINGS ${path} in_offtrack REGEX "^namespace offtrack")
    math(EXPR n "${n} + 1")
    if(in_offtrack)
      string(APPEND bodies "#include \"${path}\"\n")
    else()
      string(APPEND bodies "namespace offtrack_unity_${n} {\n#include \"${path}\"\n}\n")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES includes)
  list(JOIN includes "\n" includes)
  set(text "// Generated by tests/CMakeLists.txt (OFFTRACK_UNITY_TESTS): the suite as one unit.\n")
  string(APPEND text "${includes}\n${bodies}")
  file(CONFIGURE OUTPUT ${file} CONTENT "${text}" @ONLY)
endfunction()

function(offtrack_add_test_suite area)
  cmake_parse_arguments(PARSE_ARGV 1 suite "RUNS_COMMAND" "" "SOURCES;LIBS")
  offtrack_check_sources(${CMAKE_CURRENT_SOURCE_DIR}/${area} ${suite_SOURCES})
  list(TRANSFORM suite_SOURCES PREPEND ${area}/)
  if(OFFTRACK_UNITY_TESTS)
    # Units of at most 19 files (the geom suite in two, so that two cores share it at the end of
    # the build).
    list(LENGTH suite_SOURCES count)
    math(EXPR units "(${count} + 18) / 19")
    math(EXPR size "(${count} + ${units} - 1) / ${units}")
    set(unit_files "")
    foreach(u RANGE 1 ${units})
      math(EXPR first "(${u} - 1) * ${size}")
      list(SUBLIST suite_SOURCES ${first} ${size} chunk)
      set(unit ${CMAKE_CURRENT_BINARY_DIR}/test_${area}_${u}.cpp)
      offtrack_unity_test_source(${unit} ${chunk})
      list(APPEND unit_files ${unit})
    endforeach()
    add_executable(test_${area} ${unit_files} $<TARGET_OBJECTS:offtrack_catch_main>)
    target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${area})
    # GCC 12 reports std::string's operator+ inlined into the one unit as out of bounds
    # (-Warray-bounds, -Wstringop-overflow: false positives in its own <bits/char_traits.h>, GCC
    # bug 105651); the file-by-file build of the same files (the README's, -Werror in CI) keeps
    # both warnings.
    target_compile_options(test_${area} PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
  else()
    add_executable(test_${area} ${suite_SOURCES} $<TARGET_OBJECTS:offtrack_catch_main>)
  endif()
  target_link_libraries(test_${area} PRIVATE offtrack_test_common ${suite_LIBS})
  target_precompile_headers(test_${area} REUSE_FROM offtrack_test_pch)
  if(suite_RUNS_COMMAND AND TARGET offtrack)
    add_dependencies(test_${area} offtrack)
  endif()
  catch_discover_tests(test_${area} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES ${offtrack_test_environment})
endfunction()

offtrack_add_test_suite(geom
  SOURCES bicycle_chain_test.cpp bicycle_constraints_test.cpp bicycle_pitch_test.cpp
          bicycle_quartic_test.cpp clearance_test.cpp convex_overlap_test.cpp corner_test.cpp
          curvature_test.cpp envelope_union_test.cpp eu_annulus_test.cpp overrun_test.cpp
          regulatory_test.cpp
          plan_path_test.cpp
          rear_guide_test.cpp tight_stretches_test.cpp
          design_roundabout_test.cpp design_turnaround_test.cpp design_turn_test.cpp kerb_return_test.cpp euler_savary_test.cpp euler_savary_point_test.cpp events_test.cpp extreme_test.cpp jet_test.cpp metrics_test.cpp
          path_test.cpp steady_test.cpp swept_test.cpp tractrix_test.cpp translation_test.cpp
          sayers_test.cpp steered_axle_test.cpp turning_circle_test.cpp unit_bresse_test.cpp
          work_test.cpp
  LIBS offtrack::geom fmt::fmt)
offtrack_add_test_suite(io
  SOURCES atomic_file_test.cpp bicycle_params_file_test.cpp design_vehicles_test.cpp
          ifc_alignment_test.cpp vehicle_library_test.cpp
          landxml_test.cpp output_policy_test.cpp path_file_test.cpp plan_test.cpp plausibility_test.cpp template_inline_test.cpp toml_reader_test.cpp vehicle_file_test.cpp
          writers_test.cpp
  LIBS offtrack::io fmt::fmt)
offtrack_add_test_suite(validation
  SOURCES aashto_table_test.cpp reference_test.cpp
  LIBS offtrack::io fmt::fmt)
offtrack_add_test_suite(cli RUNS_COMMAND
  SOURCES analyze_test.cpp bad_input_test.cpp bicycle_test.cpp corner_test.cpp curvature_test.cpp
          design_kerb_return_test.cpp design_roundabout_test.cpp design_turnaround_test.cpp
          envelope_test.cpp overrun_test.cpp plan_template_test.cpp plan_test.cpp render_test.cpp
          reverse_sheet_test.cpp sheet_runs_test.cpp speed_warning_test.cpp
          serve_test.cpp signals_test.cpp steady_test.cpp trace_test.cpp turning_circle_test.cpp
          vehicle_library_test.cpp vehicle_test.cpp vehicle_test_test.cpp
  LIBS offtrack::io offtrack::geom fmt::fmt)
# cli.serve needs the command's `serve` (-DOFFTRACK_SERVE=OFF leaves it out).
set_source_files_properties(cli/serve_test.cpp PROPERTIES
                            COMPILE_DEFINITIONS $<$<BOOL:${OFFTRACK_SERVE}>:OFFTRACK_SERVE=1>)
if(OFFTRACK_UNITY_TESTS)
  target_compile_definitions(test_cli PRIVATE $<$<BOOL:${OFFTRACK_SERVE}>:OFFTRACK_SERVE=1>)
endif()
offtrack_add_test_suite(render
  SOURCES dxf_test.cpp far_arc_test.cpp ink_raster_test.cpp layout_test.cpp math_text_test.cpp output_test.cpp paper_test.cpp plot_contour_test.cpp
          plot_test.cpp scale_test.cpp
  LIBS offtrack::render offtrack::compose fmt::fmt)
offtrack_add_test_suite(compose RUNS_COMMAND
  SOURCES design_labels_test.cpp figure_content_test.cpp figure_labels_test.cpp figure_print_test.cpp figures_test.cpp figures_figliolini_sketches_test.cpp
          figures_sayers_test.cpp figures_wang_test.cpp sheet_aashto_test.cpp sheet_arrows_test.cpp
          plan_run_test.cpp sheet_labels_test.cpp sheet_maneuver_test.cpp
          style_file_test.cpp
  LIBS offtrack::compose fmt::fmt)

# The server (`offtrack serve`, tests/serve/api_test.py): each case starts the server on a free
# port in a fresh project folder and checks one endpoint or guard; stdlib Python only.
if(TARGET offtrack AND OFFTRACK_SERVE)
  foreach(name files template plan analyze save_then_analyze toml_round_trip template_error render
               static_page bad_json body_cap deep_json path_traversal wrong_host missing_token
               methods concurrent_clients time_limit read_time_limit signals latency)
    add_test(NAME serve.api.${name}
             COMMAND ${OFFTRACK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/serve/api_test.py ${name}
                     $<TARGET_FILE:offtrack> ${PROJECT_SOURCE_DIR})
    set_tests_properties(serve.api.${name} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# The bad-input table (tests/bad/cases.txt): one test bad.NAME per line.
if(TARGET offtrack)
  include(bad/cases.cmake)
  get_property(offtrack_tests DIRECTORY PROPERTY TESTS)
  list(FILTER offtrack_tests INCLUDE REGEX "^bad\\.")
  if(offtrack_test_environment)
    set_tests_properties(${offtrack_tests} PROPERTIES ${offtrack_test_environment})
  endif()
endif()

# The gallery: every template sheet renders to the committed PNG, byte for byte or within the
# pixel tolerance of png_compare (another Cairo or FreeType may shade anti-aliasing differently).
add_executable(png_compare gallery/png_compare.cpp)
target_link_libraries(png_compare PRIVATE PkgConfig::CAIRO offtrack_warnings)
file(GLOB OFFTRACK_GALLERY_TEMPLATES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/aashto/*.toml
     ${PROJECT_SOURCE_DIR}/templates/sayers/*.toml ${PROJECT_SOURCE_DIR}/templates/plan/*.toml
     ${PROJECT_SOURCE_DIR}/templates/steered/*.toml)
foreach(template ${OFFTRACK_GALLERY_TEMPLATES})
  get_filename_component(dir ${template} DIRECTORY)
  get_filename_component(group ${dir} NAME)
  get_filename_component(name ${template} NAME_WE)
  add_test(NAME gallery.${group}.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gallery/check.sh $<TARGET_FILE:png_compare>
                   ${PROJECT_SOURCE_DIR}/gallery/${group}-${name}.png $<TARGET_FILE:offtrack>
                   render ${template} --dpi 100)
endforeach()

# The design sheets (gallery/design-sheets.txt: NAME | ARGS): each committed
# gallery/design-NAME.png must render again (the same tolerance).
file(STRINGS ${PROJECT_SOURCE_DIR}/gallery/design-sheets.txt offtrack_design_sheets)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/gallery/design-sheets.txt)
foreach(line IN LISTS offtrack_design_sheets)
  if(line MATCHES "^[ \t]*(#|$)")
    continue()
  endif()
  if(NOT line MATCHES "^([^|]*)\\|(.*)$")
    message(FATAL_ERROR "gallery/design-sheets.txt: malformed line: ${line}")
  endif()
  string(STRIP "${CMAKE_MATCH_1}" name)
  string(STRIP "${CMAKE_MATCH_2}" args)
  separate_arguments(args UNIX_COMMAND "${args}")
  add_test(NAME gallery.design.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gallery/check.sh $<TARGET_FILE:png_compare>
                   ${PROJECT_SOURCE_DIR}/gallery/design-${name}.png
                   sh ${CMAKE_CURRENT_SOURCE_DIR}/gallery/design_sheet.sh $<TARGET_FILE:offtrack>
                   ${args})
endforeach()

# The regulatory test sheets (gallery/vehicle-test-sheets.txt: NAME | ARGS of `offtrack vehicle
# test`): each committed gallery/vehicle-test-NAME.png must render again (the same tolerance).
file(STRINGS ${PROJECT_SOURCE_DIR}/gallery/vehicle-test-sheets.txt offtrack_vehicle_test_sheets)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/gallery/vehicle-test-sheets.txt)
foreach(line IN LISTS offtrack_vehicle_test_sheets)
  if(line MATCHES "^[ \t]*(#|$)")
    continue()
  endif()
  if(NOT line MATCHES "^([^|]*)\\|(.*)$")
    message(FATAL_ERROR "gallery/vehicle-test-sheets.txt: malformed line: ${line}")
  endif()
  string(STRIP "${CMAKE_MATCH_1}" name)
  string(STRIP "${CMAKE_MATCH_2}" args)
  separate_arguments(args UNIX_COMMAND "${args}")
  add_test(NAME gallery.vehicle_test.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gallery/check.sh $<TARGET_FILE:png_compare>
                   ${PROJECT_SOURCE_DIR}/gallery/vehicle-test-${name}.png
                   sh ${CMAKE_CURRENT_SOURCE_DIR}/gallery/design_sheet.sh $<TARGET_FILE:offtrack>
                   ${args})
endforeach()

# The figures (`offtrack figure`): each committed gallery/figure-NAME.png must render again (the
# same tolerance).
file(GLOB OFFTRACK_GALLERY_FIGURES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/gallery/figure-*.png)
foreach(png ${OFFTRACK_GALLERY_FIGURES})
  get_filename_component(file ${png} NAME_WE)
  string(REGEX REPLACE "^figure-" "" name ${file})
  add_test(NAME gallery.figure.${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gallery/check.sh $<TARGET_FILE:png_compare> ${png}
                   $<TARGET_FILE:offtrack>
                   figure ${name} --dpi 300 --caption below)
endforeach()

# The install tree: a consumer project builds against find_package(offtrack), and the installed
# command finds its data under its own prefix.
add_test(NAME install.consumer.find_package
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})

# The repository itself: the layer rule of docs/architecture.md, and formatting (.clang-format).
add_test(NAME repo.layers.includes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/layers.cmake)
find_program(OFFTRACK_CLANG_FORMAT NAMES clang-format-14 clang-format)
add_test(NAME repo.format.clang_format
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/repo/format.sh ${PROJECT_SOURCE_DIR}
                 $<IF:$<BOOL:${OFFTRACK_CLANG_FORMAT}>,${OFFTRACK_CLANG_FORMAT},clang-format>)
set_tests_properties(repo.format.clang_format PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME repo.docs.architecture
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/docs.cmake)
add_test(NAME repo.names.test_cases
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/repo/names.cmake)

# The label-collision measure (issue 7): for every shipped sheet and the test templates, the label
# ink within 0.25 mm of other dark ink is at most 1 % (tests/collision/check.sh).
if(TARGET offtrack)
  # It reads the PNGs with libpng (Debian libpng-dev, which libcairo2-dev depends on).
  pkg_check_modules(OFFTRACK_LIBPNG REQUIRED IMPORTED_TARGET libpng)
  add_executable(collision_measure ${CMAKE_CURRENT_SOURCE_DIR}/collision/collision_measure.cpp)
  target_link_libraries(collision_measure PRIVATE PkgConfig::OFFTRACK_LIBPNG offtrack_warnings)
  file(GLOB OFFTRACK_COLLISION_TEMPLATES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/templates/aashto/*.toml ${PROJECT_SOURCE_DIR}/templates/sayers/*.toml
       ${PROJECT_SOURCE_DIR}/templates/plan/*.toml ${CMAKE_CURRENT_SOURCE_DIR}/data/templates/*.toml)
  foreach(template ${OFFTRACK_COLLISION_TEMPLATES})
    get_filename_component(dir ${template} DIRECTORY)
    get_filename_component(group ${dir} NAME)
    get_filename_component(name ${template} NAME_WE)
    add_test(NAME collision.${group}.${name}
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/collision/check.sh
                     $<TARGET_FILE:collision_measure> $<TARGET_FILE:offtrack> render ${template})
  endforeach()
  # Every figure of `offtrack figure --list` (issue 10), iterated by the script so that figures
  # added later are measured without a new test.
  add_test(NAME collision.figures.every_listed_figure
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/collision/figures.sh
                   $<TARGET_FILE:collision_measure> $<TARGET_FILE:offtrack>)
endif()

# The live page (web/, `offtrack serve`). Its modules under node: web.corner.fillet (corner.js),
# web.path_model.round_trip (path_model.js), web.live.policy (api.js: superseded requests dropped,
# never queued), web.svg.dashed (svg.js: dashed lines only where they are in the window). The
# page in a real browser, headless Chromium driven by Selenium
# (browser.serve.drag: drag, "fits", save, analyze agrees, latency marks, screenshot vs
# gallery/serve-drag.png). Each skips (77) with a message when its tools are missing.
find_program(OFFTRACK_NODE node)
foreach(case corner.fillet path_model.round_trip live.policy svg.dashed)
  string(REGEX REPLACE "\\..*$" "" file ${case})
  if(OFFTRACK_NODE)
    add_test(NAME web.${case} COMMAND ${OFFTRACK_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/${file}_test.mjs)
  else()
    add_test(NAME web.${case} COMMAND sh -c "echo 'SKIP: web.${case}: node is not installed'; exit 77")
  endif()
  set_tests_properties(web.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
if(TARGET offtrack AND OFFTRACK_SERVE)
  # The Debian python, which has python3-selenium (a pyenv on PATH may not).
  find_program(OFFTRACK_BROWSER_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(OFFTRACK_BROWSER_PYTHON python3)
  add_test(NAME browser.serve.drag
           COMMAND ${OFFTRACK_BROWSER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser/drag_test.py
                   --offtrack $<TARGET_FILE:offtrack> --png-compare $<TARGET_FILE:png_compare>
                   --templates ${PROJECT_SOURCE_DIR}/templates
                   --expected ${PROJECT_SOURCE_DIR}/gallery/serve-drag.png)
  # 90 s: the issue's bound for the whole test (a hang guard, not a speed criterion). Not
  # RUN_SERIAL: the latency it prints is a figure, not a check (the notes quote an idle run), and
  # a serial test holds a core idle while the others drain.
  set_tests_properties(browser.serve.drag PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90)
endif()

# Scheduling: ctest -j2 starts the tests in the order of their cost (the run times it recorded, or
# COST where it has none, as in a fresh clone), else in the order they are declared, which put the
# longest non-suite tests (5-8 s each) last, one core idle while they ran. These start first (the
# bad-table case: 8 s under the sanitizers, where it came last).
foreach(test browser.serve.drag collision.figures.every_listed_figure serve.api.concurrent_clients
             serve.api.latency install.consumer.find_package web.live.policy
             bad.kerb_clearance_overrun_everywhere)
  if(TEST ${test})
    set_tests_properties(${test} PROPERTIES COST 10)
  endif()
endforeach()
