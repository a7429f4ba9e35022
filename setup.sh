#!/usr/bin/env bash
# inkline's one entry point on a fresh Debian 12 machine:
#   ./setup.sh demo   install what is missing, build the Release inkline program (only it),
#                     render the default sample scene
#   ./setup.sh test   install what is missing (and the test-only packages), build Release and
#                     Debug (ASan + UBSan), run the whole test suite through CTest on both
#   ./setup.sh build  install what is missing and build Release only
#   ./setup.sh fuzz [SECONDS]
#                     install clang, build the libFuzzer targets of tests/fuzz (ASan + UBSan)
#                     and run each for SECONDS (default 60) from its seed corpus; fails on
#                     any crash, sanitizer report, hang (10 s an input) or input past 512 MB
# Idempotent: packages already installed, meshes already unpacked and builds up to date
# are left alone.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

PACKAGES=(build-essential cmake ninja-build pkg-config
          libopenmesh-dev libcgal-dev libglm-dev libosmesa6-dev libcairo2-dev libpugixml-dev
          libgtest-dev libbenchmark-dev libcgal-demo)
# Only the tests use these: chromium plays the animated SVG of a sequence, poppler-utils'
# pdfinfo counts a sequence PDF's pages and measures pages, inkscape reads the layers back;
# tests/distributed runs `inkline plan` chunks on a private single-node Slurm (slurm-wlm,
# with a munged of its own: munge) and under GNU parallel (parallel), parses every frame
# (libxml2-utils' xmllint), picks free ports (iproute2's ss) and finds processes (procps).
TEST_PACKAGES=(chromium poppler-utils inkscape slurm-wlm munge parallel libxml2-utils iproute2
               procps)
# The fuzz targets are built with clang and run with libFuzzer (part of the test command).
FUZZ_PACKAGES=(clang-14 libclang-rt-14-dev)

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

fuzz() {  # fuzz SECONDS: every target of tests/fuzz, one after the other
  build fuzz
  local seconds="$1" failed=0
  mkdir -p build/fuzz/corpus build/fuzz/artifacts
  for target in build/fuzz/fuzz/fuzz_*; do
    local name="${target##*/fuzz_}" work="build/fuzz/corpus/${target##*/fuzz_}"
    mkdir -p "$work"
    echo "inkline: fuzzing $name for ${seconds} s"
    # New inputs go to the work corpus (build/); the seeds in the repository stay as they are.
    if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        "$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=512 -print_final_stats=1 \
        -artifact_prefix="build/fuzz/artifacts/$name-" "$work" "tests/fuzz/corpus/$name" \
        > "build/fuzz/$name.log" 2>&1; then
      echo "inkline: fuzz_$name found a problem: build/fuzz/$name.log, input in build/fuzz/artifacts/" >&2
      tail -n 30 "build/fuzz/$name.log" >&2
      failed=1
    fi
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "build/fuzz/$name.log" | tr '\n' ' ' | sed 's/^/  /'
    echo
  done
  return "$failed"
}

cmd="${1:-demo}"
case "$cmd" in
  demo|test|build) ;;
  fuzz)
    seconds="${2:-60}"
    case "$seconds" in ''|*[!0-9]*) echo "usage: ./setup.sh fuzz [SECONDS]" >&2; exit 2 ;; esac ;;
  *) echo "usage: ./setup.sh [demo|test|build|fuzz [SECONDS]]" >&2; exit 2 ;;
esac

case "$cmd" in
  test) install_packages "${PACKAGES[@]}" "${TEST_PACKAGES[@]}" "${FUZZ_PACKAGES[@]}" ;;
  fuzz) install_packages "${PACKAGES[@]}" "${FUZZ_PACKAGES[@]}" ;;
  *) install_packages "${PACKAGES[@]}" ;;
esac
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
    ctest --preset debug -j "$(nproc)"
    fuzz 60 ;;
  fuzz)
    fuzz "$seconds" ;;
esac
