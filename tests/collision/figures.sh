#!/bin/sh
# The label-collision measure for every figure of `offtrack figure --list` (so figures added
# later are covered without a new test): each figure is rendered twice at 200 dpi, with only the
# layer `labels` and with every other layer, and collision_measure counts the label ink within
# 0.25 mm of other dark ink (at most 1 %). Prints one line per figure; fails if any figure fails.
#   figures.sh MEASURE OFFTRACK
set -eu
measure=$1
offtrack=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
names=$("$offtrack" figure --list | awk '{print $1}')
[ -n "$names" ] || { echo "figures.sh: no figures listed" >&2; exit 1; }
failed=""
for name in $names; do
  "$offtrack" figure "$name" --dpi 200 --layers labels -o "$dir/labels.png" 2>/dev/null
  "$offtrack" figure "$name" --dpi 200 --hide labels -o "$dir/others.png" 2>/dev/null
  if result=$("$measure" "$dir/labels.png" "$dir/others.png" --dpi 200 --max-percent 1); then
    echo "$name: $result"
  else
    echo "$name: $result  FAIL"
    failed="$failed $name"
  fi
done
[ -z "$failed" ] || { echo "over 1 %:$failed" >&2; exit 1; }
