#!/usr/bin/env bash
# The figures of docs/accuracy.md, "Hatching across frames": the carried share of hatch strokes
# (tests/tools/hatch_carry.cpp, on the SVG files alone) and the tone error (--stats), with
# coherence on and off, for the issue's triceratops turntable (640×480, 2° a frame, 20
# frames), a zoom, a sphere under a turning light and the wave sample.
#   docs/measure-hatch-coherence.sh
# Prints one line per case and mode: the mean / median / least carried share of the frame
# pairs, the mean tone error, and the hatch strokes of the first and the last frame; then, for
# the turntable with coherence on, frame by frame, how far the surface moved the strokes
# (docs/accuracy.md, "Where the 1.5 px measure stops").
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin="$PWD/build/release/inkline"
carry="$PWD/build/release/tests/hatch-carry"
[ -x "$bin" ] && [ -x "$carry" ] || { echo "build first: cmake --build --preset release" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# A UV sphere (radius 0.5, 96 × 48) as an OFF file, for the turning light.
awk 'BEGIN {
  pi = atan2(0, -1); s = 96; r = 48; n = 2 + s * (r - 1)
  print "OFF"; print n, 2 * s * (r - 1), 0
  print 0, 0, 0.5
  for (i = 1; i < r; i++) for (j = 0; j < s; j++) {
    t = pi * i / r; p = 2 * pi * j / s
    printf "%.9f %.9f %.9f\n", 0.5 * sin(t) * cos(p), 0.5 * sin(t) * sin(p), 0.5 * cos(t)
  }
  print 0, 0, -0.5
  for (j = 0; j < s; j++) print 3, 0, 1 + j, 1 + (j + 1) % s
  for (i = 1; i < r - 1; i++) for (j = 0; j < s; j++) {
    a = 1 + (i - 1) * s + j; b = 1 + (i - 1) * s + (j + 1) % s; c = a + s; d = b + s
    print 3, a, c, d; print 3, a, d, b
  }
  last = n - 1
  for (j = 0; j < s; j++) print 3, last, 1 + (r - 2) * s + (j + 1) % s, 1 + (r - 2) * s + j
}' > "$work/sphere.off"

tri=" samples/meshes/triceratops.off --fit --eye 2.5,-2.5,1.8 --up 0,0,1 --fov 35 --size 640x480 --hatch"
cases=(
  "turntable|$tri --frames 1-20 --turntable 40"
  "zoom|$tri --frames 1-20 --zoom 2"
  "light|$work/sphere.off --fit --eye 0,-3,0.6 --up 0,0,1 --fov 35 --size 640x480 --hatch --light -1,-1,1 --light-turn 60 --frames 1-20"
  "waves|samples/waves.xml --hatch"
)
for c in "${cases[@]}"; do
  name="${c%%|*}"
  args="${c#*|}"
  for mode in on off; do
    rm -f "$work"/f-*.svg
    # shellcheck disable=SC2086
    "$bin" render $args --coherence $mode -o "$work/f-####.svg" --stats "$work/s.json" -q
    summary="$("$carry" "$work"/f-*.svg | tail -1)"
    tone="$(grep -o '"tone_error": [0-9.]*' "$work/s.json" | awk '{ s += $2; n++ } END { printf "%.2f", s / n }')"
    strokes="$(grep -o '"hatch_strokes": [0-9]*' "$work/s.json" | awk 'NR == 1 { f = $2 } { l = $2 } END { print f " -> " l }')"
    printf '%s\t%s\t%s\ttone_error %s\tstrokes %s\n' "$name" "$mode" "$summary" "$tone" "$strokes"
    if [ "$name" = turntable ] && [ "$mode" = on ]; then
      "$carry" "$work"/f-*.svg | awk '/carried/ { print $NF }' > "$work/shares"
      grep -o '"moved_px": {"median": [0-9.]*}, "moved_within_measure": [0-9.]*, "carried_share_bound": [0-9.]*' "$work/s.json" |
        tr -d '{},' | awk '{ print $3, $5, $7 }' | tail -n +2 | paste - "$work/shares" > "$work/motion"
      printf '  frame\tmoved px (median)\tmoved < 1.5 px\tbound\tcarried share\n' > "$work/motion.txt"
      awk '{ printf "  %d\t%s\t%s\t%s\t%s\n", NR + 1, $1, $2, $3, $4 }' "$work/motion" >> "$work/motion.txt"
    fi
  done
done
cat "$work/motion.txt"
