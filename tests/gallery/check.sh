#!/bin/sh
# One gallery check: run COMMAND... -o OUT.png and compare OUT.png with EXPECTED, identical bytes
# or within the pixel tolerance of png_compare (tests/gallery/png_compare.cpp: a shade of
# anti-aliasing from another Cairo or FreeType passes, a changed drawing does not). On a mismatch
# the rendered image and a diff image (differing pixels in red) are kept in
# $OFFTRACK_GALLERY_DIFFS (default: the build tree's gallery-diffs/).
#   check.sh PNG_COMPARE EXPECTED OFFTRACK render TEMPLATE --dpi 100
#   check.sh PNG_COMPARE EXPECTED OFFTRACK figure NAME --dpi 150
set -eu
compare=$1
expected=$2
shift 2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$@" -o "$dir/out.png" 2>/dev/null
cmp -s "$dir/out.png" "$expected" && exit 0
keep=${OFFTRACK_GALLERY_DIFFS:-gallery-diffs}
mkdir -p "$keep"
name=$(basename "$expected" .png)
if "$compare" "$expected" "$dir/out.png" --diff "$keep/$name.diff.png"; then
  exit 0
fi
cp "$dir/out.png" "$keep/$name.actual.png"
echo "gallery: '$*' no longer renders to $expected (rendered: $keep/$name.actual.png, diff:" \
  "$keep/$name.diff.png); if the change is meant, run sh gallery/generate.sh and" \
  "sh gallery/generate_figures.sh, look at the images, and commit" >&2
exit 1
