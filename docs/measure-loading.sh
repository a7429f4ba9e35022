#!/usr/bin/env bash
# The figures of docs/performance.md ("Loading large meshes"): a closed generated mesh
# (tests/tools/make_mesh.cpp) of 5 k … 4 M triangles as text OFF, binary PLY and binary STL,
# drawn whole at 2048² by each program given, RUNS times each (default 3): the medians of the
# wall time, of --stats' load and total [ms], and of the peak resident memory
# (/usr/bin/time -v), and the fitted exponent of frame time and memory against faces
# (least squares on log-log, over 50 k … 4 M).
#   docs/measure-loading.sh [PROGRAM...]      (default: build/release/inkline)
# e.g. with the program of main built in /tmp/old: docs/measure-loading.sh /tmp/old/build/inkline build/release/inkline
# The meshes are written to build/meshes/ (make-mesh: build/release/tests/make-mesh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
gen=build/release/tests/make-mesh
[ -x "$gen" ] || { echo "build first: cmake --build --preset release" >&2; exit 1; }
programs=("$@")
[ ${#programs[@]} -gt 0 ] || programs=(build/release/inkline)
runs=${RUNS:-3}
sizes=(${SIZES:-5000 50000 500000 1000000 4000000})
formats=(${FORMATS:-off ply stl})
mkdir -p build/meshes
for n in "${sizes[@]}"; do
  [ -f "build/meshes/m$n.stl" ] || "$gen" "$n" "build/meshes/m$n" >/dev/null
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
printf 'program\tformat\tfaces\twall_s\tload_ms\ttotal_ms\tpeak_mb\n'
for prog in "${programs[@]}"; do
  for fmt in "${formats[@]}"; do
    for n in "${sizes[@]}"; do
      rows=()
      for ((r = 0; r < runs; ++r)); do
        /usr/bin/time -v -o "$work/time" "$prog" render "build/meshes/m$n.$fmt" --size 2048x2048 \
          -o "$work/out.svg" --stats "$work/stats.json" -q
        rows+=("$(python3 - "$work/time" "$work/stats.json" <<'PY'
import json, re, sys
t = open(sys.argv[1]).read()
wall = t.split("Elapsed (wall clock) time (h:mm:ss or m:ss): ")[1].split("\n")[0].split(":")
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1))
ms = json.load(open(sys.argv[2]))["frames"][0]["ms"]
print(float(wall[-2]) * 60 + float(wall[-1]), ms["load"], ms["total"], rss / 1024)
PY
)")
      done
      printf '%s\n' "${rows[@]}" | python3 -c "
import sys, statistics as s
r = [list(map(float, l.split())) for l in sys.stdin if l.strip()]
m = [s.median(c) for c in zip(*r)]
print('$prog\t$fmt\t$n\t%.2f\t%.0f\t%.0f\t%.0f' % tuple(m))"
    done
  done
done | tee "$work/table"
python3 - "$work/table" <<'PY'
import math, sys
rows = [l.split("\t") for l in open(sys.argv[1]) if l.strip()]
groups = {}
for p, f, n, wall, load, total, mb in rows:
    groups.setdefault((p, f), []).append((int(n), float(total), float(load), float(mb)))
def slope(pts):
    pts = [(math.log(x), math.log(y)) for x, y in pts if x >= 50000 and y > 0]
    mx = sum(x for x, _ in pts) / len(pts); my = sum(y for _, y in pts) / len(pts)
    return sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
for (p, f), g in groups.items():
    if len([1 for n, *_ in g if n >= 50000]) < 2: continue
    print("%s\t%s\texponent: frame %.2f, load %.2f, memory %.2f" % (
        p, f, slope([(n, t) for n, t, _, _ in g]), slope([(n, l) for n, _, l, _ in g]),
        slope([(n, m) for n, _, _, m in g])))
PY
