#!/bin/sh
# Builds Offtrack with AddressSanitizer and UndefinedBehaviorSanitizer
# (-fsanitize=address,undefined -fno-sanitize-recover=all: the first report fails the test) in
# build-sanitize/ and runs tests there (leak detection on).
#   usage: sh tools/sanitize.sh [all|ci|CTEST_REGEX]
#     all (default)  the whole suite but install.* (builds everything)
#     ci             the CI subset, what .ci/run adds after the README's test command: the engine,
#                    the readers and writers, the renderer, the composition (sheets, figures,
#                    styles), the fuzz regressions and the whole bad-input table —
#                    ctest -R '^(geom|io|render|compose|fuzz|bad)\.' (builds offtrack, without
#                    `serve`, and those suites only)
#     CTEST_REGEX    the tests matching it (builds everything), e.g. '^cli\.trace\.'
# Prints the wall and CPU time of the build and of the tests. Run it with `nice` on a shared
# machine. The sanitizer build compiles one unity unit a folder for the libraries and the command
# like the README's build, and each test suite as one unit too (-DOFFTRACK_UNITY_TESTS=ON,
# tests/CMakeLists.txt: each test file in a namespace of its own): half the CPU of file by file
# for the libraries, a third for the suites, which keeps CI inside its budget; a report still
# names the source file and line (the unity unit includes the files, so `-g1` keeps their names,
# and a failing check prints its file's __FILE__). `OFFTRACK_SANITIZE_UNITY=OFF sh
# tools/sanitize.sh` builds everything file by file instead (the other build mode). The test
# suites' own code (cases, oracles) has AddressSanitizer but not UBSan
# (-DOFFTRACK_TESTS_WITHOUT_UBSAN=ON, tests/CMakeLists.txt): the code under test has both.
# The code off the hot path (io, compose, the command: cmake/OfftrackSources.cmake) is compiled at
# -O0 (-DOFFTRACK_OFF_HOT_PATH_OPTIONS): the same checks, none optimised away, in about half the
# compile time of -O1; the engine and the renderer keep -O1. The executables are linked without
# PIE (-no-pie): the instrumented command carries 690 000 relative relocations (the sanitizers'
# records of its globals and checks) that the loader applied at every start, 1 in 5 of the
# start-up time of a run that only reads its input (the bad table runs it 221 times, and every
# test case of a suite is a process of its own). gold links them (CMakeLists.txt): half the time.
set -eu
cd "$(dirname "$0")/.."
dir=build-sanitize
what=${1:-all}
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1 -O1"
launcher=""
command -v ccache >/dev/null 2>&1 && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
generator=""
command -v ninja >/dev/null 2>&1 && generator="-G Ninja"
# The fuzz-regression replayers (fuzz/replay.cmake): one a folder of fuzz/regressions/ with files.
replay_targets() {
  for d in fuzz/regressions/*/; do
    if [ -n "$(ls -A "$d")" ]; then printf 'replay_%s ' "$(basename "$d")"; fi
  done
}
case $what in
  all) targets="" regex="" exclude='^install\.' serve=ON ;;
  # ci leaves out the largest searches and layouts, which the README's test command runs: the
  # hammerhead turnarounds, the label measure on the gallery's sheets and design sheets (it lays
  # out every sheet and runs the command: 50 s instrumented), the preview sample caps' raster
  # oracle (the raster oracle itself stays in, at the default caps).
  ci) targets="--target offtrack test_geom test_io test_render test_compose $(replay_targets)"
      regex='^(geom|io|render|compose|fuzz|bad)\.'
      exclude='^(install\.|geom\.bicycle_pitch\.newton_agrees|geom\.design_turnaround\.hammerhead|compose\.design_labels\.|compose\.figure_labels\.no_label_on_label_or_marker_on_any_gallery_sheet|geom\.swept\.raised_step_caps)'
      serve=OFF ;;  # the command without `serve` (its suite is not in the subset)
  *) targets="" regex=$what exclude='^install\.' serve=ON ;;
esac
# shellcheck disable=SC2086
cmake -S . -B "$dir" $generator -DCMAKE_BUILD_TYPE=RelWithDebInfo $launcher \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined -no-pie" -DOFFTRACK_BUILD_BENCH=OFF \
  -DOFFTRACK_UNITY_BUILD="${OFFTRACK_SANITIZE_UNITY:-ON}" -DOFFTRACK_TESTS_WITHOUT_UBSAN=ON \
  -DOFFTRACK_UNITY_TESTS="${OFFTRACK_SANITIZE_UNITY:-ON}" -DOFFTRACK_OFF_HOT_PATH_OPTIONS=-O0 \
  -DOFFTRACK_SERVE=$serve >/dev/null
# CPU seconds (user + system) of the finished children of this shell, from `times` run in this
# shell (not a subshell) into FILE.
cpu() { awk 'NR == 2 { split($1, u, "m"); split($2, s, "m");
  printf "%.0f\n", u[1] * 60 + u[2] + s[1] * 60 + s[2] }' "$1"; }
mkdir -p "$dir"
t0=$(date +%s)
times >"$dir/times0"
# shellcheck disable=SC2086
cmake --build "$dir" -j2 $targets
t1=$(date +%s)
times >"$dir/times1"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
# Not install.*: it links a consumer project, built without the sanitizer runtime, against the
# installed (sanitized) libraries; it checks packaging, which the ordinary build tests.
if [ -n "$regex" ]; then
  ctest --test-dir "$dir" -j2 --output-on-failure -R "$regex" -E "$exclude" || status=$?
else
  ctest --test-dir "$dir" -j2 --output-on-failure -E "$exclude" || status=$?
fi
t2=$(date +%s)
times >"$dir/times2"
c0=$(cpu "$dir/times0") c1=$(cpu "$dir/times1") c2=$(cpu "$dir/times2")
echo "sanitize.sh ($what): build $((t1 - t0)) s wall, $((c1 - c0)) s CPU;" \
  "tests $((t2 - t1)) s wall, $((c2 - c1)) s CPU"
exit $status
