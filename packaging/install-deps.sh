#!/usr/bin/env bash
# Installs every Debian package that building and testing Aerotri needs.
# Idempotent: packages already present are skipped; apt-get update runs at most once.
set -euo pipefail

# The FLANN matching baseline uses OpenCV's flann module (cv::flann, FLANN's kd-tree and
# autotuned indices built into OpenCV), so libflann-dev is not needed; the plots are drawn by
# widgets/plot_view.cc, so Qt Charts is not either.
PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqt6opengl6-dev
  libvtk9-dev libceres-dev libcgal-dev libopencv-dev liblz4-dev
  libgeographiclib-dev libgdal-dev gdal-bin libproj-dev proj-data libeigen3-dev
  nlohmann-json3-dev libsqlite3-dev libexiv2-dev libtiff-dev
  libgtest-dev libgmock-dev googletest
  xvfb xauth libgl1-mesa-dri
  colmap  # tests only: e2e checks that COLMAP reads and re-projects the exported model
  dpkg-dev file appstream  # the .deb: cpack's dpkg-shlibdeps, ctest package_deb's checks
  clang libclang-rt-14-dev  # the sanitizer/fuzz build (README): ASan, UBSan, libFuzzer
  openmpi-bin libopenmpi-dev  # run --distributed over MPI ranks (CMake AEROTRI_MPI, issue 19)
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
