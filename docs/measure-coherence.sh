#!/usr/bin/env bash
# The coherence figures of docs/accuracy.md ("Coherence"): the dash crawl of a turntable
# (the foundation camera, 2° a frame, 20 frames, --style dashed) measured on the SVG files
# alone by tests/tools/dash_crawl.cpp, for each mesh and mode given.
#   docs/measure-coherence.sh [MESH...]      (default: triceratops fandisk armadillo)
# Prints one line per mesh and mode: the mean and median jumped share of the 19 frame pairs,
# and the dashes and jumped dashes per frame (the share's two counts).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin=build/release/inkline
crawl=build/release/tests/dash-crawl
[ -x "$bin" ] && [ -x "$crawl" ] || { echo "build first: cmake --build --preset release" >&2; exit 1; }
meshes=("$@")
[ ${#meshes[@]} -gt 0 ] || meshes=(triceratops fandisk armadillo)
modes=("" "--coherence off" "--phase-carry image" "--phase-carry edge" "--linking particles" "--visibility exact"
       "--visibility exact --linking naive" "--visibility exact --linking naive --coherence off")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for mesh in "${meshes[@]}"; do
  for mode in "${modes[@]}"; do
    rm -f "$work"/*.svg
    # shellcheck disable=SC2086
    "$bin" render "samples/meshes/$mesh.off" --fit --eye 2.5,-2.5,1.8 --up 0,0,1 --fov 35 \
      --size 512x512 --frames 1-20 --turntable 40 --style dashed $mode -o "$work/f-####.svg" -q
    out="$("$crawl" --causes 16 "$work"/f-*.svg)"
    summary="$(grep '^pairs' <<<"$out")"
    counts="$(grep '^causes' <<<"$out" | awk -F'\t' '{split($1, a, " "); split($2, j, " ");
      printf "%.1f dashes/frame\t%.2f jumped/frame", a[4] / 19, a[4] * j[2] / 19}')"
    printf '%s\t%s\t%s\t%s\n' "$mesh" "${mode:-(default)}" "$summary" "$counts"
  done
done
