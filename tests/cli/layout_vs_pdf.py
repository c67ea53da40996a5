#!/usr/bin/env python3
"""The DXF's paper-space layout, drawn by ezdxf's drawing add-on (matplotlib), against the PDF of
the same sheet rastered by pdftoppm: the long straight lines of the sheet (frame, column rules,
title-block rules: rows and columns of the raster that are dark over a third of the page or more)
must be at the same places on paper within TOL_MM. Also writes the two rasters side by side.

usage: layout_vs_pdf.py SHEET.dxf SHEET.pdf SIDE_BY_SIDE.png [DPI]
Prints one line per matched line and "ok"; exits 1 on a mismatch.
"""
import subprocess
import sys
import tempfile

import ezdxf
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from ezdxf.addons.drawing import Frontend, RenderContext  # noqa: E402
from ezdxf.addons.drawing.matplotlib import MatplotlibBackend  # noqa: E402
from ezdxf.addons.drawing.properties import LayoutProperties  # noqa: E402

TOL_MM = 0.5


def layout_raster(dxf_file, dpi):
    doc = ezdxf.readfile(dxf_file)
    names = [n for n in doc.layout_names() if n != "Model"]
    layout = doc.layout(names[0])
    w, h = layout.dxf.paper_width, layout.dxf.paper_height
    fig = plt.figure(figsize=(w / 25.4, h / 25.4), dpi=dpi)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_axis_off()
    props = LayoutProperties.from_layout(layout)
    props.set_colors("#ffffff")
    ctx = RenderContext(doc)
    Frontend(ctx, MatplotlibBackend(ax)).draw_layout(layout, finalize=False, layout_properties=props)
    ax.set_xlim(0, w)
    ax.set_ylim(0, h)
    ax.set_facecolor("white")
    fig.patch.set_facecolor("white")
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())[:, :, :3].astype(float).mean(axis=2)
    plt.close(fig)
    return img, w, h


def pdf_raster(pdf_file, dpi):
    with tempfile.TemporaryDirectory() as d:
        subprocess.run(["pdftoppm", "-r", str(dpi), "-png", "-singlefile", pdf_file, f"{d}/p"],
                       check=True)
        img = plt.imread(f"{d}/p.png")
    if img.dtype != np.uint8:
        img = img * 255.0
    img = img[:, :, :3].mean(axis=2) if img.ndim == 3 else img
    return img.astype(float)


def long_lines(img, axis, dpi):
    """Positions (mm from the top/left) of rows (axis=1) or columns (axis=0) dark over a third of
    the image's extent, merged where adjacent."""
    dark = img < 128
    share = dark.mean(axis=axis)
    idx = np.nonzero(share > 1 / 3)[0]
    groups = []
    for i in idx:
        if groups and i - groups[-1][-1] <= 1:
            groups[-1].append(i)
        else:
            groups.append([i])
    return [25.4 * (np.mean(g) + 0.5) / dpi for g in groups]


def main():
    dxf_file, pdf_file, out = sys.argv[1:4]
    dpi = int(sys.argv[4]) if len(sys.argv) > 4 else 200
    a, w, h = layout_raster(dxf_file, dpi)
    b = pdf_raster(pdf_file, dpi)
    rows = min(a.shape[0], b.shape[0])
    cols = min(a.shape[1], b.shape[1])
    a, b = a[:rows, :cols], b[:rows, :cols]
    ok = True
    for axis, name in ((1, "horizontal"), (0, "vertical")):
        la, lb = long_lines(a, axis, dpi), long_lines(b, axis, dpi)
        if len(la) != len(lb) or not la:
            print(f"{name} lines: DXF layout {['%.2f' % x for x in la]}, PDF {['%.2f' % x for x in lb]}")
            ok = False
            continue
        for x, y in zip(la, lb):
            good = abs(x - y) <= TOL_MM
            ok = ok and good
            print(f"{name} line at {y:8.2f} mm (PDF) {x:8.2f} mm (DXF layout): {x - y:+.3f} mm"
                  f"{'' if good else '  FAIL'}")
    side = np.concatenate([b, np.full((rows, 20), 255.0), a], axis=1)
    plt.imsave(out, side.astype(np.uint8), cmap="gray", vmin=0, vmax=255)
    print("ok" if ok else "MISMATCH")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
