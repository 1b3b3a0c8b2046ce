#!/usr/bin/env bash
# The sanitizer build of the test suite: the kernel, the plugins, the host and
# their unit tests built with -fsanitize=address,undefined in a sub-build, then
# run, plus one short scenario through vedo-sim. Any report fails the test.
set -euo pipefail
src=$1
bin=$2/asan
# -O1: sanitizers want some optimisation, and it compiles faster than -O2.
cmake -S "$src" -B "$bin" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-O1 -DVEDO_SANITIZE=ON >/dev/null
targets="vedo-sim spheres walls contact-laws capsules test-unit test-plugin-spheres test-plugin-walls test-plugin-contact-laws test-plugin-capsules"
if ! cmake --build "$bin" -j2 --target $targets >"$bin/build.log" 2>&1; then
  grep -E "error" -A5 "$bin/build.log" | head -60
  echo "the sanitizer build failed (full log: $bin/build.log)"
  exit 1
fi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export OMP_NUM_THREADS=2
for t in test-unit test-plugin-spheres test-plugin-walls test-plugin-contact-laws test-plugin-capsules; do
  "$bin/bin/$t" >/dev/null
  echo "sanitized $t: ok"
done
out=$(mktemp -d)
# The quick start's pour, shortened: sanitized code runs about 10x slower.
sed 's/end_time: .*/end_time: 0.06/' "$src/scenarios/quickstart.yaml" >"$out/quickstart.yaml"
"$bin/bin/vedo-sim" run --quiet --output "$out/q.h5" "$out/quickstart.yaml" >/dev/null
echo "sanitized vedo-sim run quickstart: ok"
rm -rf "$out"
