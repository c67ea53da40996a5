#!/usr/bin/env python3
"""The DXF's paper-space layout, drawn by ezdxf's drawing add-on (matplotlib), against the PDF of
the same sheet rastered by pdftoppm: the long straight lines of the sheet (frame, the column's
rule, title-block and legend rules: rows and columns of the raster dark over 40 % of the page)
must be at the same places on paper within TOL_MM, each way. Also writes the two rasters side by
side (the gallery's dxf-layout image).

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
    # The sheet's layout: the paper-space layout that holds entities (dxflib adds an empty one).
    layouts = [doc.layout(n) for n in doc.layout_names() if n != "Model"]
    layout = max(layouts, key=len)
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


def long_lines(img, axis, dpi, share_min):
    """Lines along the page: rows (axis=1) or columns (axis=0) with more than `share_min` of their
    pixels dark, grouped where they lie within 0.5 mm (a thick or anti-aliased rule is one line).
    Returns (position in mm from the top/left, darkest share) per line."""
    share = (img < 160).mean(axis=axis)
    idx = np.nonzero(share > share_min)[0]
    gap = max(1, round(0.5 / 25.4 * dpi))
    groups = []
    for i in idx:
        if groups and i - groups[-1][-1] <= gap:
            groups[-1].append(i)
        else:
            groups.append([i])
    return [(25.4 * (np.mean(g) + 0.5) / dpi, float(share[g].max())) for g in groups]


def matched(strong, weak, name, a_name, b_name):
    """Each line of `strong` (dark over 40 % of the page) has one of `weak` (over 20 %) within
    TOL_MM."""
    ok = True
    for x, _ in strong:
        near = min(weak, key=lambda w: abs(w[0] - x), default=None)
        d = None if near is None else near[0] - x
        good = d is not None and abs(d) <= TOL_MM
        ok = ok and good
        where = "none" if d is None else f"{near[0]:8.2f} mm ({d:+.3f} mm)"
        print(f"{name} line at {x:8.2f} mm in the {a_name}: {b_name} {where}"
              f"{'' if good else '  FAIL'}")
    return ok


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
        pdf_strong, pdf_weak = long_lines(b, axis, dpi, 0.4), long_lines(b, axis, dpi, 0.2)
        dxf_strong, dxf_weak = long_lines(a, axis, dpi, 0.4), long_lines(a, axis, dpi, 0.2)
        if not pdf_strong:
            print(f"no {name} lines in the PDF")
            ok = False
        ok = matched(pdf_strong, dxf_weak, name, "PDF", "DXF layout") and ok
        ok = matched(dxf_strong, pdf_weak, name, "DXF layout", "PDF") and ok
    side = np.concatenate([b, np.full((rows, 20), 255.0), a], axis=1)
    plt.imsave(out, side.astype(np.uint8), cmap="gray", vmin=0, vmax=255)
    print("ok" if ok else "MISMATCH")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
