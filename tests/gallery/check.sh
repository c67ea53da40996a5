#!/bin/sh
# One gallery check: run COMMAND... -o OUT.png and compare OUT.png byte for byte with EXPECTED.
#   check.sh EXPECTED OFFTRACK render TEMPLATE --dpi 100
#   check.sh EXPECTED OFFTRACK figure NAME --dpi 150
set -eu
expected=$1
shift
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$@" -o "$dir/out.png" 2>/dev/null
if ! cmp -s "$dir/out.png" "$expected"; then
  echo "gallery: '$*' no longer renders to $expected;" \
    "run sh gallery/generate.sh and sh gallery/generate_figures.sh, and commit" >&2
  exit 1
fi
