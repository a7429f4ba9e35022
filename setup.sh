#!/usr/bin/env bash
# inkline's one entry point on a fresh Debian 12 machine:
#   ./setup.sh demo   install what is missing, build the Release inkline program (only it),
#                     render the default sample scene
#   ./setup.sh test   install what is missing (and the test-only packages), build Release and
#                     Debug (ASan + UBSan), run the whole test suite through CTest on both
#   ./setup.sh build  install what is missing and build Release only
# Idempotent: packages already installed, meshes already unpacked and builds up to date
# are left alone.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

PACKAGES=(build-essential cmake ninja-build pkg-config
          libopenmesh-dev libcgal-dev libglm-dev libosmesa6-dev libcairo2-dev libpugixml-dev
          libgtest-dev libbenchmark-dev libcgal-demo)
# Only the tests use these: chromium plays the animated SVG of a sequence, poppler-utils'
# pdfinfo counts a sequence PDF's pages.
TEST_PACKAGES=(chromium poppler-utils)

install_packages() {  # install_packages PACKAGE...: those not installed yet
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "inkline: missing Debian packages: ${missing[*]}" >&2
    echo "inkline: run as root:  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
  echo "inkline: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

build() {  # build PRESET [TARGET]: everything, or only TARGET
  [ -f "build/$1/build.ninja" ] || cmake --preset "$1" >/dev/null
  cmake --build --preset "$1" -j "$(nproc)" ${2:+--target "$2"}
}

cmd="${1:-demo}"
case "$cmd" in
  demo|test|build) ;;
  *) echo "usage: ./setup.sh [demo|test|build]" >&2; exit 2 ;;
esac

if [ "$cmd" = test ]; then
  install_packages "${PACKAGES[@]}" "${TEST_PACKAGES[@]}"
else
  install_packages "${PACKAGES[@]}"
fi
bash samples/fetch-meshes.sh
case "$cmd" in
  demo)
    build release inkline
    ./build/release/inkline ;;
  build)
    build release ;;
  test)
    build release
    ctest --preset release -j "$(nproc)"
    build debug
    ctest --preset debug -j "$(nproc)" ;;
esac
