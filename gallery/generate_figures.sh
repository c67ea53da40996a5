#!/bin/sh
# Renders every paper figure (`offtrack figure --list`) to gallery/figure-NAME.png at 300 dpi (line art), captions below.
#   gallery/generate_figures.sh [path/to/offtrack]   (default: build/offtrack)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
offtrack=${1:-"$here/../build/offtrack"}
names=$("$offtrack" figure --list | awk '{print $1}')
[ -n "$names" ] || { echo "generate_figures.sh: no figures listed" >&2; exit 1; }
for name in $names; do
  "$offtrack" figure "$name" -o "$here/figure-$name.png" --dpi 300 --caption below
  echo "figure-$name.png"
done
