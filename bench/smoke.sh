#!/usr/bin/env bash
# Smoke run of bench/compare for the test suite (not a timing): the settle case at tiny N
# (10 x 10 x 8 = 800 spheres), 100 steps, one repeat, one thread, nothing installed.
# The peers are skipped when liggghts / lmp are not installed; vedo-sim's physics columns
# are "n/a" when Debian's python3-h5py is missing.
#
# usage: bench/smoke.sh [VEDO_SIM]    (default: bench/compare builds its own vedo-sim)
# environment: SMOKE_THREADS="1" (e.g. "1 2" to include 2 threads / 2 MPI ranks)
set -euo pipefail
BENCH="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/vedo-smoke.XXXXXX")"
trap 'rm -rf "$work"' EXIT
if [ -n "${1:-}" ]; then VEDO_SIM="$(realpath "$1")"; export VEDO_SIM; fi
export SIZES=tiny REPEATS=1 NSTEPS=100 THREADS="${SMOKE_THREADS:-1}" INSTALL=0 QUIET_WAIT=0 OUT="$work/run"
export TIMEOUT="${TIMEOUT:-300}"
if ! "$BENCH/compare" > "$work/table" 2> "$work/log"; then
  cat "$work/log" "$work/table" >&2
  echo "smoke: bench/compare failed" >&2
  exit 1
fi
cat "$work/table"
fail() { echo "smoke: $*" >&2; cat "$work/log" >&2; exit 1; }
grep -q '^| N | threads/ranks | code | particle-steps/s' "$work/table" || fail "no table header"
grep -q '^| 800 | 1 | vedo-sim | [0-9]' "$work/table" || fail "no vedo-sim row"
command -v liggghts >/dev/null 2>&1 && { grep -q '^| 800 | 1 | LIGGGHTS | [0-9]' "$work/table" || fail "no LIGGGHTS row"; }
command -v lmp >/dev/null 2>&1 && { grep -q '^| 800 | 1 | LAMMPS | [0-9]' "$work/table" || fail "no LAMMPS row"; }
tail -n 1 "$work/table" | grep -Eq '^ratio_vs_liggghts_1t_100k=(n/a|[0-9.]+)$' || fail "last line is not ratio_vs_liggghts_1t_100k=X"
# Free fall for 100 steps: every code must have the same kinetic energy (1e-9 relative).
python3 - "$work/run/results.csv" <<'EOF' || fail "kinetic energies differ between codes"
import csv, sys
ke = {r["code"]: float(r["ke_trans"]) for r in csv.DictReader(open(sys.argv[1])) if r["status"] == "ok" and r["ke_trans"]}
print("smoke: final KE per code:", ke)
vals = list(ke.values())
sys.exit(0 if all(abs(v - vals[0]) <= 1e-9 * abs(vals[0]) for v in vals) else 1)
EOF
echo "smoke: ok"
