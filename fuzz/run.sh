#!/usr/bin/env bash
# Runs every fuzz target of a -DVEDO_FUZZ=ON tree for a bounded number of
# inputs from the committed seed corpus: fuzz/run.sh BUILD_DIR RUNS.
# New inputs go to a scratch corpus, never into the repository; a crash
# leaves its input in BUILD_DIR/fuzz-artifacts/ and fails the script.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
runs=${2:-20000}
art="$bin/fuzz-artifacts"
mkdir -p "$art"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export OMP_NUM_THREADS=1
for t in scenario bodyfile restart; do
  work=$(mktemp -d)
  cp "$here/corpus/$t"/* "$work/"
  start=$(date +%s)
  # -rss_limit_mb: the readers' limits must keep every input far below it.
  "$bin/bin/fuzz-$t" -runs="$runs" -max_len=8192 -rss_limit_mb=2048 -timeout=60 \
    -artifact_prefix="$art/$t-" "$work" >"$art/$t.log" 2>&1 || {
    tail -40 "$art/$t.log"
    echo "fuzz-$t: failed (input in $art/)"
    exit 1
  }
  echo "fuzz-$t: $runs runs, $(( $(date +%s) - start )) s, $(grep -o 'cov: [0-9]*' "$art/$t.log" | tail -1)"
  rm -rf "$work"
done
