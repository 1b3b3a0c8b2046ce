#!/bin/sh
# Installs the VEDO build into a staging prefix, builds this folder's plugin
# against the installed SDK only, and runs the installed vedo-sim with it.
# Usage: run.sh <vedo build dir>
set -eu
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/vedo-oot-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
stage=$tmp/stage
oot=$tmp/oot-build
fail() { echo "out-of-tree: FAIL: $*" >&2; exit 1; }
# Only the installed plugin folder and --plugin-path may count.
unset VEDO_PLUGIN_PATH || true

cmake --install "$build" --prefix "$stage" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "install"; }
sim=$stage/bin/vedo-sim
[ -x "$sim" ] || fail "no $sim"
for p in spheres walls contact-laws; do
  [ -f "$stage/lib/vedo/plugins/vedo-$p.so" ] || fail "vedo-$p.so not installed in $stage/lib/vedo/plugins"
done
# The installed binary and plugins must use the installed kernel, not the
# build tree's (nor none: a plugin that cannot resolve it alone is fragile).
sdkOf() { ldd "$1" | awk '$1 ~ /^libvedo-sdk[.]so/ { print $3 }'; }
for f in "$sim" "$stage"/lib/vedo/plugins/vedo-*.so; do
  lib=$(sdkOf "$f")
  [ -n "$lib" ] && [ -f "$lib" ] && [ "$(readlink -f "$lib")" = "$(readlink -f "$stage/lib/libvedo-sdk.so.0")" ] \
    || { ldd "$f" | grep vedo; fail "$f does not resolve libvedo-sdk from $stage/lib"; }
done

cmake -S "$here" -B "$oot" -DCMAKE_PREFIX_PATH="$stage" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; fail "configure against the installed SDK"; }
grep -q "vedo-sdk_DIR:PATH=$stage/" "$oot/CMakeCache.txt" || fail "vedo-sdk was not found in $stage"
cmake --build "$oot" -j2 >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "build"; }
[ -f "$oot/vedo-linear-viscous.so" ] || fail "no $oot/vedo-linear-viscous.so"

"$sim" plugins --plugin-path "$oot" >"$tmp/plugins.txt" 2>&1 || { cat "$tmp/plugins.txt"; fail "vedo-sim plugins"; }
cat "$tmp/plugins.txt"
grep -q "^linear-viscous  0.1.0  $oot/vedo-linear-viscous.so" "$tmp/plugins.txt" || fail "plugins does not list linear-viscous"
grep -q "solver linear-viscous:" "$tmp/plugins.txt" || fail "plugins does not list the solver"
grep -Eq "^ +k +N/m " "$tmp/plugins.txt" || fail "parameter k with unit N/m not listed"
grep -Eq "^ +c +N\*s/m " "$tmp/plugins.txt" || fail "parameter c with unit N*s/m not listed"
for p in spheres walls contact-laws; do
  grep -q "^$p .* $stage/lib/vedo/plugins/vedo-$p.so" "$tmp/plugins.txt" || fail "$p not loaded from $stage"
done

mkdir "$tmp/run"
cd "$tmp/run"
rc=0
"$sim" run --quiet --plugin-path "$oot" --output "$tmp/run/result.h5" "$here/scenario.yaml" >"$tmp/run.txt" 2>&1 || rc=$?
[ "$rc" -eq 0 ] || { cat "$tmp/run.txt"; fail "run exited $rc"; }
cat "$tmp/run.txt"
[ -s "$tmp/run/result.h5" ] || fail "no result file"
grep -q "linear-viscous" "$tmp/run/result.h5" || fail "result file does not record the linear-viscous plugin"
# The dashpot acted: energy was dissipated (a law that does nothing dissipates 0).
awk '/energy:/ { for (i = 1; i < NF; i++) if ($i == "dissipated") d = $(i + 1) } END { exit !(d + 0 > 0) }' \
  "$tmp/run.txt" || fail "no energy dissipated: the law did not act"
echo "out-of-tree: ok"
