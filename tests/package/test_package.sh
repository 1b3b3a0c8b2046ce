#!/bin/sh
# The .deb a colleague gets: cpack builds it from this build tree, dpkg-deb
# extracts it into a scratch prefix (no root install), and the quick start
# runs from there with the build and source trees out of reach:
#   * no file of the package names the build or source tree;
#   * the run happens in a mount namespace where both trees are empty tmpfs
#     mounts (unshare -m), or else under strace, which must show no access to
#     either tree;
#   * vedo-sim finds its plugins in the extracted prefix, and the installed
#     vedo-plot draws the result.
# Usage: test_package.sh SOURCE_DIR BINARY_DIR. Exits 77 (skip) without
# cpack or dpkg-deb.
set -eu
src=$(cd "$1" && pwd -P)
bin=$(cd "$2" && pwd -P)
fail() { echo "FAIL: $*"; exit 1; }
for tool in cpack dpkg-deb; do
  command -v $tool >/dev/null 2>&1 || { echo "skip: needs $tool"; exit 77; }
done
work=$(mktemp -d /tmp/vedo-package.XXXXXX)
trap 'rm -rf "$work"' EXIT

# 1. Build the package (cpack installs this build tree into its staging folder).
cpack -G DEB --config "$bin/CPackConfig.cmake" -B "$work/out" > "$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack failed"; }
deb=$(ls "$work"/out/vedo_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || { cat "$work/cpack.log"; fail "no vedo_*.deb made"; }
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) kB)"
dpkg-deb -f "$deb" Package Version Architecture Depends
dpkg-deb -f "$deb" Depends | grep -q libhdf5 || fail "Depends lacks the HDF5 library"

# 2. Extract into a scratch prefix.
root=$work/root
dpkg-deb -x "$deb" "$root"
p=$root/usr
for f in bin/vedo-sim bin/vedo-plot bin/colloids-analysis bin/sieve-analysis bin/concrete-analysis \
         share/vedo/scenarios/quickstart.yaml share/doc/vedo/README.md share/doc/vedo/mattress.md \
         include/vedo/Plugin.hpp lib/cmake/vedo-sdk/vedo-sdkConfig.cmake; do
  [ -e "$p/$f" ] || fail "package lacks $f"
done
ls "$p"/lib/vedo/plugins/vedo-spheres.so "$p"/lib/vedo/plugins/vedo-walls.so >/dev/null ||
  fail "package lacks the plugins"

# 3. No file of the package names the build or the source tree (RPATHs,
#    compiled-in search paths, scripts).
if grep -rlF "$bin" "$root" > "$work/refs" || grep -rlF "$src" "$root" >> "$work/refs"; then
  cat "$work/refs"
  fail "package files name the build or source tree"
fi

# 4. The quick start from the extracted prefix, the trees out of reach.
mkdir "$work/run"
cat > "$work/quickstart.sh" <<EOF
set -e
cd "$work/run"
"$p/bin/vedo-sim" plugins > plugins.txt
"$p/bin/vedo-sim" run --progress never "$p/share/vedo/scenarios/quickstart.yaml" > summary.txt
"$p/bin/vedo-plot" series quickstart.h5 -o energy.pdf > /dev/null
EOF
hidden=no
if unshare -m sh -c "mount -t tmpfs none '$bin' && mount -t tmpfs none '$src'" 2>/dev/null; then
  unshare -m sh -c "mount -t tmpfs none '$bin' && mount -t tmpfs none '$src' && sh '$work/quickstart.sh'" \
    2> "$work/err.txt" || { cat "$work/err.txt"; fail "the quick start failed from the package"; }
  hidden="yes (empty mounts over both)"
elif command -v strace >/dev/null 2>&1; then
  # No mount namespace here (a container without CAP_SYS_ADMIN): watch instead.
  strace -f -qq -e trace=%file -o "$work/trace" sh "$work/quickstart.sh" 2> "$work/err.txt" ||
    { cat "$work/err.txt"; fail "the quick start failed from the package"; }
  if grep -F -e "\"$bin" -e "\"$src" "$work/trace" | head -5 | grep .; then
    fail "the installed vedo-sim looked into the build or source tree"
  fi
  hidden="watched (strace: no access to either)"
else
  # Neither: step 3 (no file names either tree) is the guarantee.
  sh "$work/quickstart.sh" 2> "$work/err.txt" || { cat "$work/err.txt"; fail "the quick start failed from the package"; }
fi
grep -q "$p/lib/vedo/plugins" "$work/run/plugins.txt" || { cat "$work/run/plugins.txt"; fail "plugins not searched in the prefix"; }
grep -qF "$bin" "$work/run/plugins.txt" && fail "the plugin search path names the build tree"
grep -q "^done: " "$work/run/summary.txt" || { cat "$work/run/summary.txt"; fail "no summary"; }
[ -s "$work/run/quickstart.h5" ] && [ -s "$work/run/quickstart.xmf" ] || fail "no result file"
head -c 4 "$work/run/energy.pdf" | grep -q "%PDF" || fail "vedo-plot from the package drew nothing"
grep "^done: \|energy balance" "$work/run/summary.txt"
echo "package: quick start ran from $p (build and source trees hidden: $hidden)"
