#!/bin/sh
# One gallery check: render TEMPLATE to a 100-dpi PNG and compare it byte for byte with EXPECTED.
#   check.sh OFFTRACK TEMPLATE EXPECTED
set -eu
exe=$1 template=$2 expected=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$exe" render "$template" -o "$dir/out.png" --dpi 100 2>/dev/null
if ! cmp -s "$dir/out.png" "$expected"; then
  echo "gallery: $template no longer renders to $expected; run sh gallery/generate.sh and commit" >&2
  exit 1
fi
