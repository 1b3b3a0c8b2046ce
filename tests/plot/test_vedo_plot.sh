#!/bin/sh
# vedo-plot on a small mattress run: every sub-command writes a non-empty PNG,
# a bad dataset name fails, and check_figures.py checks units on every axis,
# readable legends, round contour steps, no overlapping labels, vector PDF/SVG
# and 300 dpi PNG. Usage: test_vedo_plot.sh SOURCE_DIR BINARY_DIR
# Exits 77 (skip) when python3-h5py or python3-matplotlib is missing.
set -eu
src=$1
bin=$2
plot=$src/tools/vedo-plot
if ! /usr/bin/python3 -c 'import h5py, matplotlib' 2>/dev/null; then
  echo "skip: needs python3-h5py and python3-matplotlib"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# 7 x 7 mattress, the red ball touching after 0.017 s; 11 frames.
cat > run.yaml <<'YAML'
vedo: 1
plugins: [spheres, walls, contact-laws]
system: {dt: 1.0e-4, end_time: 0.1, output: {file: run.h5, every: 0.01}}
models:
  red: {shape: sphere, radius: 0.8, density: 1000, group: red}
  blue: {shape: sphere, radius: 0.15, density: 1000, group: blue}
  edge: {shape: cylinder, radius: 0.15, half_length: 1.05, density: 1000, behavior: fixed, group: boundary}
objects:
  - {model: red, position: [0, 0, 1.0], velocity: [0, 0, -3.0]}
  - lattice: {model: blue, type: sc, origin: [-0.9, -0.9, 0], spacing: 0.3, count: [7, 7, 1]}
  - {model: edge, position: [0, -1.2, 0], axis: [1, 0, 0]}
  - {model: edge, position: [0, 1.2, 0], axis: [1, 0, 0]}
  - {model: edge, position: [-1.2, 0, 0], axis: [0, 1, 0]}
  - {model: edge, position: [1.2, 0, 0], axis: [0, 1, 0]}
interactions:
  - {between: [blue, blue], solver: two-way-spring, bonds: initial-neighbours, params: {k: 1.0e5}}
  - {between: [blue, boundary], solver: two-way-spring, bonds: initial-neighbours, params: {k: 1.0e5}}
  - {between: [red, blue], solver: one-way-spring, params: {k: 1.0e6}}
YAML
"$bin/bin/vedo-sim" run --quiet --progress never run.yaml

fail() { echo "FAIL: $*"; exit 1; }
png() { # file exists, is non-empty and starts with the PNG signature
  [ -s "$1" ] || fail "$1 missing or empty"
  [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$1 is not a PNG"
}

"$plot" snapshot run.h5 --projection xz --times 0:0.1:4 --walls -o side.png
png side.png
"$plot" snapshot run.h5 --projection xy --color speed --groups blue,red --cols 2 -o top.png
png top.png
"$plot" snapshot run.h5 --projection 3d --color displacement --times 0.05 -o 3d.png
png 3d.png
"$plot" contour run.h5 --group blue --times 0.02,0.05,0.1 -o contour.png
png contour.png
"$plot" series run.h5 -o energy.png
png energy.png
"$plot" series run.h5 contacts pairs body:1:vz -o series.png
png series.png
"$plot" series run.h5 --list | grep -qx kinetic_translational || fail "--list lacks kinetic_translational"

# Errors are errors: a non-zero exit and no file.
if "$plot" series run.h5 no_such_dataset -o bad.png 2>/dev/null; then fail "bad dataset accepted"; fi
[ ! -e bad.png ] || fail "bad.png written"
if "$plot" snapshot run.h5 --groups green -o bad.png 2>/dev/null; then fail "bad group accepted"; fi
if "$plot" series run.h5 -o bad.jpeg 2>/dev/null; then fail "unknown figure format accepted"; fi
[ ! -e bad.jpeg ] || fail "bad.jpeg written"
# No overlap warnings from any figure kind.
"$plot" snapshot run.h5 --projection xz --times 0:0.1:6 --walls -o warn.pdf 2> warn.txt
if [ -s warn.txt ]; then cat warn.txt; fail "vedo-plot warned"; fi
/usr/bin/python3 "$src/tests/plot/check_figures.py" "$plot" run.h5
echo "vedo-plot: all figures written"
