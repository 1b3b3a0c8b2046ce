#!/usr/bin/env bash
# A full disk under a run (issue 17, point 3): on small tmpfs mounts the run
# must print the error, close the file cleanly and exit 1 (never 139: HDF5's
# exit handler closing a half-closed file), leaving the frames flushed before
# readable and the sidecar naming no frame the file lacks. Skipped (77) where
# a tmpfs cannot be mounted (not root, no CAP_SYS_ADMIN).
# usage: disk_full.sh VEDO_SIM PLUGIN_DIR
set -uo pipefail
sim=$1
plugins=$2
work=$(mktemp -d)
mnt=$work/mnt
mkdir "$mnt"
cleanup() { umount "$mnt" 2>/dev/null; rm -rf "$work"; }
trap cleanup EXIT
if ! mount -t tmpfs -o size=64k tmpfs "$mnt" 2>/dev/null; then
  echo "skip: cannot mount a tmpfs here (needs root)"
  exit 77
fi
umount "$mnt"
command -v h5ls >/dev/null || { echo "FAIL: h5ls (hdf5-tools) is missing"; exit 1; }
fail() { echo "FAIL: $*"; cat "$work/err" 2>/dev/null; exit 1; }

# 1000 falling beads: ~24 KB of static data, ~40 KB per frame.
scenario() {
  cat > "$work/s.yaml" <<YAML
vedo: 1
plugins: [spheres, walls, contact-laws]
system:
  dt: 1.0e-5
  end_time: $1
  output: {file: out.h5, every: 1.0e-4}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, behavior: mobile, group: beads}
  floor: {shape: plane, behavior: fixed, group: walls, density: 0}
objects:
  - lattice: {model: bead, type: sc, origin: [-0.0099, -0.0099, 0.002], spacing: 2.2e-3, count: [10, 10, 10]}
  - {model: floor, position: [0, 0, 0]}
interactions:
  - between: [beads, beads]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
  - between: [beads, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
YAML
}

# Runs on a fresh tmpfs of $1; sets rc.
run_on() {
  umount "$mnt" 2>/dev/null
  mount -t tmpfs -o "size=$1" tmpfs "$mnt" || fail "mount size=$1"
  (cd "$work" && OMP_NUM_THREADS=1 "$sim" run --quiet --plugin-path "$plugins" \
     --output "$mnt/out.h5" s.yaml >"$work/out" 2>"$work/err")
  rc=$?
  [ "$rc" -ne 139 ] || fail "size=$1: segmentation fault (exit 139)"
  [ "$rc" -eq 1 ] || fail "size=$1: exit $rc, expected 1"
  grep -q "No space left on device" "$work/err" || fail "size=$1: no ENOSPC message"
}

frames_in_file() { h5ls "$mnt/out.h5/frames/position" | sed -n 's/.*{\([0-9]*\)\/Inf.*/\1/p'; }
frames_in_sidecar() { grep -c '<Grid Name="step_' "$mnt/out.xmf"; }

# The file cannot even be made: nothing is left under the result's name.
scenario 2.0e-3
run_on 40k
[ ! -e "$mnt/out.h5" ] || fail "40k: a half-made out.h5 is left"
[ ! -e "$mnt/out.h5.partial" ] || fail "40k: out.h5.partial is left"
echo "40k: exit 1, nothing left: ok"

# The first frame's flush fails: the file and its sidecar hold no frame.
run_on 200k
[ -e "$mnt/out.h5" ] || fail "200k: no out.h5"
n=$(frames_in_file) || fail "200k: out.h5 does not open"
[ "$n" = 0 ] || fail "200k: $n frames, expected 0"
[ "$(frames_in_sidecar)" = 0 ] || fail "200k: the sidecar names frames"
echo "200k: exit 1 at the first flush, file readable with 0 frames: ok"

# A later flush fails: every frame the sidecar names is in the file and reads.
scenario 2.0e-2
run_on 1m
n=$(frames_in_file) || fail "1m: out.h5 does not open"
s=$(frames_in_sidecar)
[ "$s" -ge 2 ] || fail "1m: only $s frames in the sidecar"
[ "$s" -le "$n" ] || fail "1m: the sidecar names $s frames, the file has $n"
h5dump -d /frames/position -s "$((s - 1)),0,0" -c "1,1000,3" "$mnt/out.h5" >/dev/null ||
  fail "1m: the last frame the sidecar names does not read"
grep -q "the frames written up to t = " "$work/err" || fail "1m: no word of the frames kept"
echo "1m: exit 1 after $s frames (file $n), all readable: ok"
