#!/bin/sh
# Regenerates the gallery: every template sheet (templates/aashto, sayers, plan, steered) as a 100-dpi PNG
# named GROUP-NAME.png. CI renders each again and compares the bytes (tests/gallery/check.sh), so
# commit the regenerated files together with any change that alters a drawing.
#   sh gallery/generate.sh [path/to/offtrack]      (default: build/offtrack)
set -eu
cd "$(dirname "$0")/.."
exe=${1:-build/offtrack}
for t in templates/aashto/*.toml templates/sayers/*.toml templates/plan/*.toml templates/steered/*.toml; do
  group=$(basename "$(dirname "$t")")
  name=$(basename "$t" .toml)
  "$exe" render "$t" -o "gallery/$group-$name.png" --dpi 100 2>/dev/null || {
    echo "gallery: $t failed" >&2
    exit 1
  }
  echo "gallery/$group-$name.png"
done
