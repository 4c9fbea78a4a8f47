#!/usr/bin/env bash
# ctest package_deb (label "package"): builds the .deb of a configured and built build folder
# with cpack, checks its contents and metadata, extracts it into an empty dpkg root (dpkg -x:
# no root rights, no chroot) and runs the installed aerotri-cli from there:
#   aerotri-cli version            must print the project version,
#   aerotri-cli demo --scale S     must write report.json (the whole pipeline, installed files only).
# Usage: test_package.sh BUILD_DIR VERSION [DEMO_SCALE]
set -euo pipefail
build=$(cd "$1" && pwd)
version=$2
scale=${3:-0.05}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/aerotri-package.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "test_package: $*" >&2; exit 1; }

# The package. cpack installs the built targets; it does not build them.
(cd "$build" && cpack -G DEB -B "$tmp/cpack" >"$tmp/cpack.log" 2>&1) ||
  { cat "$tmp/cpack.log" >&2; fail "cpack failed"; }
deb=$(ls "$tmp"/cpack/*.deb 2>/dev/null | head -n1)
[ -n "$deb" ] || fail "cpack wrote no .deb (see $tmp/cpack.log)"
echo "package: $(basename "$deb"), $(du -k "$deb" | cut -f1) KiB"
[ "$(dpkg-deb -f "$deb" Package)" = aerotri ] || fail "package name is not aerotri"
[ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "package version is not $version"
depends=$(dpkg-deb -f "$deb" Depends)
echo "depends: $depends"
case "$depends" in *proj-data*) ;; *) fail "Depends lacks proj-data" ;; esac
case "$depends" in *libgdal*) ;; *) fail "Depends lacks libgdal (dpkg-shlibdeps did not run?)" ;; esac

# Into a clean root.
root="$tmp/root"
dpkg -x "$deb" "$root"
cli="$root/usr/bin/aerotri-cli"
[ -x "$cli" ] || fail "usr/bin/aerotri-cli is not in the package"

# What the metainfo promises (GUI builds): the desktop entry it launches, the icon and binary
# the entry names. appstreamcli validate-tree checks the installed tree the way software
# centres read it.
metainfo="$root/usr/share/metainfo/org.aerotri.Aerotri.metainfo.xml"
if [ -x "$root/usr/bin/aerotri" ]; then
  [ -f "$metainfo" ] || fail "the GUI is packaged without its metainfo"
  launchable=$(sed -n 's:.*<launchable type="desktop-id">\(.*\)</launchable>.*:\1:p' "$metainfo")
  desktop="$root/usr/share/applications/$launchable"
  [ -f "$desktop" ] || fail "metainfo launches $launchable, which is not installed"
  exec_name=$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$desktop")
  [ -x "$root/usr/bin/$exec_name" ] || fail "$launchable runs '$exec_name', not in usr/bin"
  icon=$(sed -n 's/^Icon=//p' "$desktop")
  ls "$root"/usr/share/icons/hicolor/*/apps/"$icon".* >/dev/null 2>&1 ||
    fail "$launchable names icon '$icon', not in usr/share/icons/hicolor"
  if command -v appstreamcli >/dev/null; then
    appstreamcli validate-tree --no-net "$root" || fail "appstreamcli validate-tree failed"
  fi
else
  [ ! -f "$metainfo" ] || fail "a package without the GUI must not carry its metainfo"
fi

# The installed CLI, from a folder outside the source and build trees.
cd "$tmp"
out=$("$cli" version)
echo "version: $out"
case "$out" in *"$version"*) ;; *) fail "aerotri-cli version printed '$out', not $version" ;; esac
"$cli" demo --out "$tmp/demo" --scale "$scale" >"$tmp/demo.log" 2>&1 ||
  { tail -n 30 "$tmp/demo.log" >&2; fail "installed aerotri-cli demo failed"; }
[ -s "$tmp/demo/report.json" ] || fail "demo wrote no report.json"
tail -n 3 "$tmp/demo.log"
echo "test_package: ok"
