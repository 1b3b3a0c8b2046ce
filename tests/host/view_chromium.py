#!/usr/bin/python3
"""`vedo-sim view` in a real browser: the quick start (cut to three steps) is
viewed, headless Chromium (software WebGL) opens the page, and
* the page's DOM after rendering says it drew every bead of the last frame
  (data-bodies-drawn, set by the page from the frame it shows);
* its screenshot shows them: in the middle of the picture (away from the
  legend and the controls) at least 1 % of the pixels have the colour of the
  bodies' colormap, which neither the background nor the grey walls have.

Usage: view_chromium.py SOURCE_DIR VEDO_SIM. Exits 77 (skip) without Chromium
(Debian: chromium; .ci/run installs it).
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py
import matplotlib.image
import numpy as np

src, sim = sys.argv[1], sys.argv[2]
chromium = shutil.which("chromium") or shutil.which("chromium-browser")
if not chromium:
    print("skip: needs chromium")
    sys.exit(77)
BROWSER = [chromium, "--headless", "--no-sandbox", "--use-angle=swiftshader",
           "--enable-unsafe-swiftshader", "--window-size=900,700", "--virtual-time-budget=10000"]

with tempfile.TemporaryDirectory() as work:
    text = open(os.path.join(src, "scenarios", "quickstart.yaml")).read()
    dt = float(re.search(r"\bdt:\s*([0-9.eE+-]+)", text).group(1))
    text = re.sub(r"\bend_time:\s*[0-9.eE+-]+", "end_time: %g" % (3 * dt), text, count=1)
    text = re.sub(r"\bevery:\s*[0-9.eE+-]+", "every: %g" % dt, text, count=1)
    scen = os.path.join(work, "q.yaml")
    open(scen, "w").write(text)
    h5 = os.path.join(work, "q.h5")
    subprocess.run([sim, "run", "--quiet", "--output", h5, scen], check=True)
    page = os.path.join(work, "q.html")
    out = subprocess.run([sim, "view", h5], check=True, capture_output=True, text=True).stdout
    print(out.strip())
    with h5py.File(h5, "r") as f:
        names = [s.decode() if isinstance(s, bytes) else s for s in f["static/group_names"][()]]
        beads = int(np.count_nonzero(np.array(names)[f["static/group"][()]] == "beads"))
    dom = subprocess.run(BROWSER + ["--dump-dom", "file://" + page], capture_output=True,
                         text=True).stdout
    body = re.search(r"<body[^>]*>", dom)
    print("DOM:", body.group(0) if body else "(no body)")
    failures = []
    if not body or 'data-rendered="yes"' not in body.group(0):
        failures.append("the page did not render (no data-rendered on <body>)")
    elif 'data-bodies-drawn="%d"' % beads not in body.group(0):
        failures.append("the page did not draw the %d beads" % beads)
    shot = os.path.join(work, "shot.png")
    subprocess.run(BROWSER + ["--screenshot=" + shot, "file://" + page], capture_output=True)
    if not os.path.exists(shot):
        failures.append("no screenshot")
    else:
        img = matplotlib.image.imread(shot)[..., :3] * 255
        h, w = img.shape[:2]
        mid = img[int(0.1 * h):int(0.85 * h), int(0.05 * w):int(0.75 * w)]
        coloured = (mid.max(axis=2) - mid.min(axis=2)) > 50
        share = float(coloured.mean())
        print("screenshot %dx%d: %.1f %% of the middle in the colormap" % (w, h, 100 * share))
        if share < 0.01:
            failures.append("the screenshot shows no bodies (%.2f %% coloured)" % (100 * share))
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
