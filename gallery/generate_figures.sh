#!/bin/sh
# Renders every paper figure (`offtrack figure --list`) to gallery/figure-NAME.png at 150 dpi.
#   gallery/generate_figures.sh [path/to/offtrack]   (default: build/offtrack)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
offtrack=${1:-"$here/../build/offtrack"}
names=$("$offtrack" figure --list | awk '{print $1}')
[ -n "$names" ] || { echo "generate_figures.sh: no figures listed" >&2; exit 1; }
for name in $names; do
  "$offtrack" figure "$name" -o "$here/figure-$name.png" --dpi 150
  echo "figure-$name.png"
done
