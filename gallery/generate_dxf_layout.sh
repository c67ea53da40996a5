#!/bin/sh
# The DXF's paper-space layout beside the PDF: renders the WB-67 plan sheet as PDF and DXF, draws
# the DXF's layout with ezdxf's drawing add-on (python3-ezdxf, python3-matplotlib) and writes both
# rasters side by side (PDF left, DXF layout right) at 100 dpi, checking that the sheet's rules
# agree within 0.5 mm (tests/cli/layout_vs_pdf.py). Not compared byte for byte by the tests
# (matplotlib's output is not ours); the test cli.plan_template.dxf_layout_is_the_pdf_sheet runs
# the same check.
#   sh gallery/generate_dxf_layout.sh [path/to/offtrack]      (default: build/offtrack)
set -eu
cd "$(dirname "$0")/.."
exe=${1:-build/offtrack}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
t=templates/plan/wb-67-intersection.toml
"$exe" render "$t" -o "$dir/sheet.pdf" -q 2>/dev/null
"$exe" render "$t" -o "$dir/sheet.dxf" -q 2>/dev/null
/usr/bin/python3 tests/cli/layout_vs_pdf.py "$dir/sheet.dxf" "$dir/sheet.pdf" \
  gallery/dxf-layout-plan-wb-67-intersection.png 100
