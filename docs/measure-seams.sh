#!/usr/bin/env bash
# The seam table of docs/distributed.md: an animation rendered in 4 chunks (inkline plan, run
# two at a time) against the same animation rendered in one run, for each warm-up K. At each
# of the 3 chunk boundaries b, the measure of the coherence issues on the frame pair (b, b+1)
# — frame b written by one chunk, b+1 by the next — read from the SVG files alone:
#   dashed: the jumped share of dash centres (tests/tools/dash_crawl.cpp; lower is steadier)
#   hatch:  the carried share of hatch strokes (tests/tools/hatch_carry.cpp; higher is steadier)
# beside the same pairs of the uninterrupted run, and that run's own spread over all its
# frame pairs (mean, and the 10th to 90th percentile).
#   docs/measure-seams.sh [dashed|hatch]...     (default: both; about 4 minutes)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin="$PWD/build/release/inkline"
crawl="$PWD/build/release/tests/dash-crawl"
carry="$PWD/build/release/tests/hatch-carry"
[ -x "$bin" ] && [ -x "$crawl" ] && [ -x "$carry" ] || { echo "build first: cmake --build --preset release" >&2; exit 1; }
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(dashed hatch)
mesh="$PWD/samples/meshes/triceratops.off"
view=(--fit --eye 2.5,-2.5,1.8 --up 0,0,1 --fov 35 --frames 1-240 --turntable 480)  # 2° a frame
boundaries=(60 120 180)
warmups=(0 4 12 24 48)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

run_jobs() {  # the plan's commands, two at a time (GNU parallel when installed)
  if command -v parallel >/dev/null; then parallel -j 2 --halt now,fail=1; else xargs -d '\n' -P 2 -I{} bash -c {}; fi
}

pair_value() {  # pair_value CASE A.svg B.svg: the measure of one frame pair
  if [ "$1" = dashed ]; then "$crawl" 16 "$2" "$3" | head -1 | awk '{print $NF}'
  else "$carry" "$2" "$3" | head -1 | awk '{print $NF}'; fi
}

spread() {  # spread CASE DIR: mean and 10th–90th percentile over the run's frame pairs
  local values
  if [ "$1" = dashed ]; then values="$("$crawl" 16 "$2"/f-*.svg | grep jumped | awk '{print $NF}')"
  else values="$("$carry" "$2"/f-*.svg | grep carried | awk '{print $NF}')"; fi
  sort -g <<<"$values" | awk '{v[NR]=$1; s+=$1} END {printf "%.3f (%.3f–%.3f)", s/NR, v[int(NR*0.1)+1], v[int(NR*0.9)]}'
}

seams() {  # seams CASE DIR: the measure at each boundary, and their mean
  local out="" sum=0 v
  for b in "${boundaries[@]}"; do
    v="$(pair_value "$1" "$(printf '%s/f-%04d.svg' "$2" "$b")" "$(printf '%s/f-%04d.svg' "$2" $((b + 1)))")"
    out+="$v "
    sum="$(awk -v a="$sum" -v b="$v" 'BEGIN {print a + b}')"
  done
  printf '%s| %.3f' "$out" "$(awk -v s="$sum" -v n="${#boundaries[@]}" 'BEGIN {print s / n}')"
}

for c in "${cases[@]}"; do
  case "$c" in
    dashed) variants=("--style dashed" "--style dashed --phase-carry image" "--style dashed --phase-settle 0.1" "--style dashed --phase-settle 0.2"
                      "--style dashed --phase-settle 0.3")
            size=(--size 512x512) ;;
    hatch) variants=("--hatch"); size=(--size 640x480) ;;
    *) echo "unknown case '$c' (dashed or hatch)" >&2; exit 2 ;;
  esac
  for v in "${variants[@]}"; do
    # shellcheck disable=SC2206
    opts=("${view[@]}" "${size[@]}" $v)
    rm -rf "$work"/*
    start=$(date +%s.%N)
    "$bin" render "$mesh" "${opts[@]}" -q -o "$work/u/f-####.svg"
    seq_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')
    echo "$v: uninterrupted run ${seq_s} s; its frame pairs $(spread "$c" "$work/u"); its seam pairs $(seams "$c" "$work/u")"
    for k in "${warmups[@]}"; do
      start=$(date +%s.%N)
      "$bin" plan "$mesh" "${opts[@]}" --chunks 4 --warmup "$k" -q -o "$work/k$k/f-####.svg" | run_jobs
      wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')
      same=0
      for f in "$work/k$k"/f-*.svg; do cmp -s "$f" "$work/u/${f##*/}" && same=$((same + 1)); done
      echo "  K=$k: seams $(seams "$c" "$work/k$k"); frames equal to the uninterrupted run's: $same of 240; 4 chunks, 2 at a time: ${wall} s"
    done
  done
done
