#!/usr/bin/python3
"""Checks what a paper needs of vedo-plot's figures, on a real result file:
every axis label carries the unit the file stores (or is a pure count), legends
use readable names, contour levels and colour-bar ticks sit on round steps, the
colormap is perceptually uniform, no two labels overlap, a .pdf or .svg holds no
raster image (bodies, curves and contours are vector paths) and a .png is 300 dpi.

Usage: check_figures.py VEDO_PLOT RUN.h5  (in a scratch directory)
"""

import importlib.machinery
import importlib.util
import math
import re
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

plot_path, run = sys.argv[1], sys.argv[2]
loader = importlib.machinery.SourceFileLoader("vedo_plot", plot_path)
spec = importlib.util.spec_from_loader("vedo_plot", loader)
vp = importlib.util.module_from_spec(spec)
loader.exec_module(vp)
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


UNIT = re.compile(r"\((m|m/s|rad/s|J|s|kg|N)\)$")
# Pure numbers: labelled by what they count, no unit.
COUNTS = {"count", "contacts", "interaction pairs", "bodies removed", "step"}


def labels_of(fig):
    out = []
    for ax in fig.axes:
        for lab in (ax.get_xlabel(), ax.get_ylabel()) + (
                (ax.get_zlabel(),) if hasattr(ax, "get_zlabel") else ()):
            if lab:
                out.append(lab)
    return out


def figure(argv):
    a = vp.parser().parse_args(argv)
    fig, _ = a.func(a)
    return fig


def round_step(step):
    m = step / 10 ** math.floor(math.log10(step))
    return any(abs(m - s) < 1e-6 for s in (1, 2, 2.5, 5, 10))


cases = {
    "snapshot-xz": ["snapshot", run, "--projection", "xz", "--times", "0:0.1:4", "--walls"],
    "snapshot-speed": ["snapshot", run, "--projection", "xy", "--color", "speed", "--cols", "2"],
    "snapshot-3d": ["snapshot", run, "--projection", "3d", "--color", "displacement",
                    "--times", "0.05"],
    "contour": ["contour", run, "--group", "blue", "--times", "0.02,0.05,0.1"],
    "series-energy": ["series", run],
    "series-mixed": ["series", run, "contacts", "pairs", "body:1:vz"],
}
expect = {  # labels each figure must show (at least)
    "snapshot-xz": {"x (m)", "z (m)"},
    "snapshot-speed": {"x (m)", "y (m)", "speed (m/s)"},
    "snapshot-3d": {"x (m)", "y (m)", "z (m)", "displacement (m)"},
    "contour": {"x (m)", "y (m)", "z displacement since t = 0 s (m)"},
    "series-energy": {"time (s)", "energy (J)"},
    "series-mixed": {"time (s)", "count", "body 1: z velocity (m/s)"},
}
for name, argv in cases.items():
    fig = figure(argv)
    labs = labels_of(fig)
    check(expect[name] <= set(labs), "%s: labels %s lack %s" % (name, labs, expect[name] - set(labs)))
    for lab in labs:
        check(UNIT.search(lab) or lab in COUNTS, "%s: label '%s' has no unit" % (name, lab))
    over = vp.overlapping_labels(fig)
    check(not over, "%s: overlapping labels %s" % (name, over))
    for ax in fig.axes:
        leg = ax.get_legend()
        for t in (leg.get_texts() if leg else []):
            check("_" not in t.get_text(), "%s: raw dataset name in legend: %s" % (name, t.get_text()))
    if name == "series-energy":
        leg = fig.axes[0].get_legend()
        texts = [t.get_text() for t in leg.get_texts()] if leg else []
        check("kinetic, translational" in texts, "series legend: %s" % texts)
    if name == "contour":
        cs = fig.axes[0].collections
        cmap = [c.get_cmap().name for c in cs if hasattr(c, "get_cmap")]
        check(cmap and cmap[0] == "viridis", "contour colormap %s, want viridis" % cmap)
        # The contour set is what the colour bar maps.
        bars = [ax._colorbar for ax in fig.axes if getattr(ax, "_colorbar", None)]
        lv = list(bars[0].mappable.levels) if bars else []
        steps = {round(b - a, 12) for a, b in zip(lv[:-1], lv[1:])}
        check(len(lv) >= 5 and all(round_step(s) for s in steps),
              "contour levels not on round steps: %s" % list(lv))
        cbar = fig.axes[-1]
        ticks = [t for t in cbar.get_yticks() if cbar.get_ylim()[0] <= t <= cbar.get_ylim()[1]]
        check(len(ticks) >= 3 and round_step(ticks[1] - ticks[0]),
              "colour-bar ticks %s not on round steps" % ticks)
    vp.plt.close(fig)


def pdf_images(path):
    data = open(path, "rb").read()
    check(data.startswith(b"%PDF"), "%s is not a PDF" % path)
    # Images are XObjects with /Subtype /Image in their (uncompressed) dictionaries.
    return len(re.findall(rb"/Subtype\s*/Image", data)), data


def pdf_paths(data):
    """Number of path-fill/stroke operators in the (deflated) content streams."""
    n = 0
    for m in re.finditer(rb"stream\r?\n(.*?)\r?\nendstream", data, re.S):
        try:
            body = zlib.decompress(m.group(1))
        except zlib.error:
            body = m.group(1)
        n += len(re.findall(rb"(?:^|\s)(?:f|S|B|f\*|b)(?=\s)", body))
    return n


for name, argv in cases.items():
    out = name + ".pdf"
    vp.main(argv + ["-o", out])
    images, data = pdf_images(out)
    check(images == 0, "%s holds %d raster images" % (out, images))
    check(pdf_paths(data) > 0, "%s draws no vector paths" % out)
    # Text stays text (a font is embedded), so the labels can be searched and edited.
    check(b"/Font" in data, "%s has no fonts" % out)

vp.main(cases["series-energy"] + ["-o", "energy.svg"])
root = ET.parse("energy.svg").getroot()
tags = [e.tag.split("}")[-1] for e in root.iter()]
check("path" in tags and "image" not in tags, "energy.svg: path %d, image %d" %
      (tags.count("path"), tags.count("image")))

vp.main(cases["contour"] + ["-o", "contour.png"])
png = open("contour.png", "rb").read()
k = png.find(b"pHYs")
ppm = struct.unpack(">I", png[k + 4:k + 8])[0] if k > 0 else 0
check(abs(ppm * 0.0254 - 300) < 1, "contour.png: %.1f dpi, want 300" % (ppm * 0.0254))

if failures:
    sys.exit("%d figure checks failed" % len(failures))
print("figures: %d kinds, units on every axis, vector PDF/SVG, 300 dpi PNG" % len(cases))
