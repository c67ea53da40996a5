#!/bin/sh
# One figure gallery check: render figure NAME to a 150-dpi PNG and compare it byte for byte with
# EXPECTED (gallery/figure-NAME.png, written by gallery/generate_figures.sh).
#   check_figure.sh OFFTRACK NAME EXPECTED
set -eu
exe=$1 name=$2 expected=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$exe" figure "$name" -o "$dir/out.png" --dpi 150 2>/dev/null
if ! cmp -s "$dir/out.png" "$expected"; then
  echo "gallery: figure $name no longer renders to $expected; run sh gallery/generate_figures.sh and commit" >&2
  exit 1
fi
