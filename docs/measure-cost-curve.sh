#!/usr/bin/env bash
# The cost curves of docs/performance.md and their plot, docs/images/cost-curve.svg: the whole
# frame (--stats total: load, renderers, frame, export) and the peak resident memory of one
# process (/usr/bin/time -v), against the face count (the generated closed mesh of
# tests/tools/make_mesh.cpp, 5 k … 4 M triangles, binary PLY, at 2048²) and against the image
# size (the triceratops, 512² … 8192²); medians of RUNS runs (default 3), and the fitted
# exponent of each curve (least squares on log-log; faces over 50 k … 4 M, sizes over 1024² …
# 8192²: the smallest runs are mostly the process's fixed costs).
#   docs/measure-cost-curve.sh [PROGRAM]      (default: build/release/inkline; about 2 minutes)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
prog="${1:-build/release/inkline}"
gen=build/release/tests/make-mesh
[ -x "$prog" ] && [ -x "$gen" ] || { echo "build first: cmake --build --preset release" >&2; exit 1; }
runs=${RUNS:-3}
faces=(5000 50000 500000 1000000 4000000)
sides=(512 1024 2048 4096 8192)
mkdir -p build/meshes
for n in "${faces[@]}"; do
  [ -f "build/meshes/m$n.ply" ] || "$gen" "$n" "build/meshes/m$n" >/dev/null
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

measure() {  # measure CURVE X ARGS...: RUNS runs of `inkline render ARGS`, a line each
  local curve="$1" x="$2"
  shift 2
  for ((r = 0; r < runs; ++r)); do
    /usr/bin/time -v -o "$work/time" "$prog" render "$@" -o "$work/out.svg" --stats "$work/stats.json" -q
    python3 - "$curve" "$x" "$work/time" "$work/stats.json" <<'PY'
import json, re, sys
t = open(sys.argv[3]).read()
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1))
print(sys.argv[1], sys.argv[2], json.load(open(sys.argv[4]))["frames"][0]["ms"]["total"], rss / 1024, sep="\t")
PY
  done
}

{
  for n in "${faces[@]}"; do measure faces "$n" "build/meshes/m$n.ply" --size 2048x2048; done
  for s in "${sides[@]}"; do measure pixels $((s * s)) samples/meshes/triceratops.off --fit --size "${s}x${s}"; done
} > "$work/curves.tsv"

python3 - "$work/curves.tsv" docs/images/cost-curve.svg <<'PY'
import math, sys
import statistics
runs = {}
for l in open(sys.argv[1]).read().split("\n"):
    if l:
        c, x, t, m = l.split("\t")
        runs.setdefault((c, float(x)), []).append((float(t), float(m)))
curves = {}  # curve: [(x, median frame ms, median peak MiB)], in the order measured
for (c, x), v in runs.items():
    curves.setdefault(c, []).append((x, statistics.median(t for t, _ in v), statistics.median(m for _, m in v)))

def slope(points):  # least squares of log y against log x
    lx = [math.log(x) for x, _ in points]; ly = [math.log(y) for _, y in points]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)

fit_from = {"faces": 50000, "pixels": 1024 * 1024}
print("curve\tx\tframe_ms\tpeak_mib")
for c, pts in curves.items():
    for x, t, m in pts: print(f"{c}\t{x:.0f}\t{t:.1f}\t{m:.1f}")
    fit = [p for p in pts if p[0] >= fit_from[c]]
    print(f"{c}\texponent\t{slope([(x, t) for x, t, _ in fit]):.2f}\t{slope([(x, m) for x, _, m in fit]):.2f}")

# The plot: two log-log panels (against faces, against pixels), frame time and memory in each.
W, H, pad = 460, 340, 60
def panel(ox, c, title, xlabel):
    pts = curves[c]
    xs = [p[0] for p in pts]; ys = [v for p in pts for v in (p[1], p[2])]
    x0, x1 = math.log10(min(xs)), math.log10(max(xs))
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    X = lambda x: ox + pad + (math.log10(x) - x0) / (x1 - x0) * (W - 1.5 * pad)
    Y = lambda y: H - pad + (y0 - math.log10(y)) / (y1 - y0) * (H - 1.7 * pad)
    out = [f'<text x="{ox + W / 2:.0f}" y="24" text-anchor="middle" font-size="15">{title}</text>']
    for e in range(int(y0), int(y1) + 1):
        out.append(f'<line x1="{ox + pad}" y1="{Y(10 ** e):.1f}" x2="{ox + W - pad / 2}" y2="{Y(10 ** e):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{ox + pad - 6}" y="{Y(10 ** e) + 4:.1f}" text-anchor="end" font-size="11">{10 ** e:g}</text>')
    for x in xs:
        label = f"{x / 1e6:g} M" if x >= 1e6 else f"{x / 1e3:g} k"
        if c == "pixels": label = f"{math.isqrt(int(x))}²"
        out.append(f'<text x="{X(x):.1f}" y="{H - pad + 16}" text-anchor="middle" font-size="11">{label}</text>')
    out.append(f'<text x="{ox + W / 2:.0f}" y="{H - 18}" text-anchor="middle" font-size="12">{xlabel}</text>')
    fit = [p for p in pts if p[0] >= fit_from[c]]
    for k, name, colour in ((1, "frame [ms]", "#1f5fbf"), (2, "peak memory [MiB]", "#c0392b")):
        e = slope([(p[0], p[k]) for p in fit])
        path = " ".join(f"{'M' if i == 0 else 'L'}{X(p[0]):.1f},{Y(p[k]):.1f}" for i, p in enumerate(pts))
        out.append(f'<path d="{path}" fill="none" stroke="{colour}" stroke-width="2"/>')
        out += [f'<circle cx="{X(p[0]):.1f}" cy="{Y(p[k]):.1f}" r="3" fill="{colour}"/>' for p in pts]
        ly = 44 + 16 * k
        out.append(f'<text x="{ox + pad + 8}" y="{ly}" font-size="12" fill="{colour}">{name}, exponent {e:.2f}</text>')
    return out

body = panel(0, "faces", "against faces (2048²)", "triangles") + panel(W, "pixels", "against image size (triceratops)", "output size")
svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * W}" height="{H}" viewBox="0 0 {2 * W} {H}" font-family="sans-serif">',
       f'<rect width="{2 * W}" height="{H}" fill="white"/>'] + body + ["</svg>"]
open(sys.argv[2], "w").write("\n".join(svg) + "\n")
PY
echo "wrote docs/images/cost-curve.svg" >&2
