#!/bin/sh
# ctest driver: runs walls.yaml with vedo-sim, reads the counts from the
# result file (h5py) and has pvpython check what ParaView shows. Exit 77
# (skipped) without pvpython or h5py.
set -e
sim="$1"; here="$(cd "$(dirname "$0")" && pwd)"
command -v pvpython >/dev/null 2>&1 || { echo "pvpython not found: skipped"; exit 77; }
/usr/bin/python3 -c "import h5py" 2>/dev/null || { echo "h5py not found: skipped"; exit 77; }
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
cp "$here/walls.yaml" "$here/box.obj" "$dir/"
cd "$dir"
"$sim" run --progress never walls.yaml
counts="$(/usr/bin/python3 -c '
import h5py, numpy
f = h5py.File("walls.h5", "r")
w = f["walls"]
fp = w["frame_points"][:]
assert len(fp) == f["frames/position"].shape[0], "frame_points per frame"
assert fp[-1] > 0, "the turning mesh wrote new points"
print(w["triangles"].shape[0], len(w["body_ids"]))
')"
pvpython "$here/walls_check.py" walls.xmf $counts
