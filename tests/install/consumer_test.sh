#!/bin/sh
# Installs the build tree into a temporary prefix and checks what a user of the install gets:
#  1. every installed header includes only installed headers (no "Internal:" header, nothing
#     from the source tree), spelt "offtrack/..." or <offtrack/...>;
#  2. a project outside the tree builds against find_package(offtrack), links offtrack::geom
#     only and includes <offtrack/geom/...> (tests/install/consumer), and its program runs;
#  3. the installed `offtrack` renders a template with its own data (<prefix>/share/offtrack),
#     run from another directory, with OFFTRACK_DATA_DIR unset and the source tree out of reach
#     of the build-tree marker file.
# Usage: consumer_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1
src=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/offtrack-install-XXXXXX")
trap 'rm -rf "$tmp"' EXIT

cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; exit 1; }
for f in bin/offtrack lib/libofftrack_geom.a lib/cmake/offtrack/offtrackConfig.cmake \
         lib/cmake/offtrack/offtrackConfigVersion.cmake include/offtrack/geom/path/path.hpp include/offtrack/version.hpp \
         share/offtrack/styles share/offtrack/templates/aashto/p.toml; do
  [ -e "$tmp/prefix/$f" ] || { echo "consumer_test: missing from the install: $f" >&2; exit 1; }
done

inc="$tmp/prefix/include"
for internal in geom/solve/adaptive.hpp geom/solve/sayers.hpp geom/solve/piecewise_model.hpp; do
  [ ! -e "$inc/offtrack/$internal" ] || { echo "consumer_test: internal header installed: $internal" >&2; exit 1; }
done
bad=$(find "$inc/offtrack" -name '*.hpp' -exec grep -H '^#include ["<]offtrack/' {} + |
  sed 's/^\([^:]*\):#include ["<]\([^">]*\)[">].*/\1 \2/' |
  while read -r file header; do [ -e "$inc/$header" ] || echo "$file includes $header"; done)
[ -z "$bad" ] || { echo "consumer_test: installed headers include headers not installed:" >&2; echo "$bad" >&2; exit 1; }

cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; exit 1; }
"$tmp/consumer/consumer"

# The installed command, away from the source tree: it must find styles/ under its prefix.
mkdir "$tmp/work"
cd "$tmp/work"
env -u OFFTRACK_DATA_DIR "$tmp/prefix/bin/offtrack" render \
  "$tmp/prefix/share/offtrack/templates/aashto/p.toml" -o p.svg
[ -s p.svg ] || { echo "consumer_test: the installed offtrack wrote no p.svg" >&2; exit 1; }
echo "consumer_test: ok"
