#!/usr/bin/env bash
# Same output before and after a change that must not change behaviour (a refactor):
# builds the `inkline` program of the commit BASE (in build/same-output/), renders every
# sample scene with every preset, with and without --hatch, to SVG, PDF and PNG with that
# program and with NEW (default: build/release/inkline), and compares each pair of files
# with `inkline diff --tol 0` (the same geometry) and `cmp` (the same bytes).
#
#   tests/same-output.sh BASE [NEW]        e.g. tests/same-output.sh 884cfed
#
# Both programs render the scenes of the current checkout (samples/*.xml), so they draw the
# same input. Prints one line per file that differs and a summary; exits 1 when any file
# differs, 0 when every file is byte-identical. Needs the sample meshes
# (samples/fetch-meshes.sh) and a release build of the current tree for NEW.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root="$(pwd)"

if [[ $# -lt 1 || $# -gt 2 || "$1" == -h || "$1" == --help ]]; then
  sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
base_rev="$(git rev-parse --short "$1^{commit}")"
new_bin="$(realpath "${2:-build/release/inkline}")"
[[ -x "$new_bin" ]] || { echo "same-output: no program at $new_bin (build it first)" >&2; exit 2; }
bash samples/fetch-meshes.sh

# The base program: the commit's tree, unpacked and built (the inkline target only).
work="$root/build/same-output"
base_src="$work/src-$base_rev"
base_build="$work/build-$base_rev"
if [[ ! -x "$base_build/inkline" ]]; then
  rm -rf "$base_src"
  mkdir -p "$base_src"
  git archive "$base_rev" | tar -x -C "$base_src"
  cmake -S "$base_src" -B "$base_build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DINKLINE_BUILD_TESTS=OFF -DINKLINE_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build "$base_build" --target inkline -j "$(nproc)"
fi
base_bin="$base_build/inkline"

# The matrix: scene × style × hatching, each to .svg, .pdf and .png.
out="$work/out-$base_rev"
rm -rf "$out"
mkdir -p "$out/base" "$out/new"
cases=()
for scene in samples/*.xml; do
  for style in plain ink brush sketchy technical; do
    for hatch in no-hatch hatch; do
      cases+=("$scene $style $hatch")
    done
  done
done

render() {  # render BIN DIR SCENE STYLE HATCH [ARGS...]
  local bin="$1" dir="$2" scene="$3" style="$4" hatch="$5"
  shift 5
  local name
  name="$(basename "$scene" .xml)-$style-$hatch"
  local args=("$scene" -q -o "$dir/$name.svg" -o "$dir/$name.pdf" -o "$dir/$name.png" "$@")
  [[ "$style" != plain ]] && args+=(--style "$style")
  [[ "$hatch" == hatch ]] && args+=(--hatch)
  "$bin" render "${args[@]}" || { echo "same-output: $bin failed on $name" >&2; return 1; }
}

# A scene the base program cannot read (written for a later feature) is left out; an
# animated scene is compared on its first frame.
echo "same-output: rendering ${#cases[@]} cases with $base_rev and with $new_bin"
skipped=0
for c in "${cases[@]}"; do
  # shellcheck disable=SC2086
  set -- $c
  extra=()
  grep -q "<animation" "$1" && extra=(--frames "$(sed -n 's/.*<animation[^>]*frames="\([0-9]*\).*/\1/p' "$1")")
  if ! "$base_bin" render "$1" -q -o "$out/probe.svg" "${extra[@]}" >/dev/null 2>&1; then
    skipped=$((skipped + 1))
    continue
  fi
  render "$base_bin" "$out/base" "$@" "${extra[@]}"
  render "$new_bin" "$out/new" "$@" "${extra[@]}"
done
rm -f "$out/probe.svg"
[[ $skipped -gt 0 ]] && echo "same-output: $skipped cases left out (the base program cannot read their scenes)"

differ=0
files=0
for a in "$out"/base/*; do
  f="$(basename "$a")"
  b="$out/new/$f"
  files=$((files + 1))
  if [[ ! -f "$b" ]]; then
    echo "missing: $f"
    differ=$((differ + 1))
    continue
  fi
  geometry=same
  if [[ "$f" == *.svg ]] && ! "$new_bin" diff --tol 0 --min 1 "$a" "$b" >/dev/null; then
    geometry=different
  fi
  if ! cmp -s "$a" "$b" || [[ "$geometry" != same ]]; then
    echo "differs: $f (geometry $geometry, bytes $(cmp -s "$a" "$b" && echo same || echo different))"
    differ=$((differ + 1))
  fi
done
echo "same-output: $files files compared, $differ differ ($out)"
[[ $differ -eq 0 ]]
