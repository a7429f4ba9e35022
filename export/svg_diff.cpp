// inkline diff's measures (export/svg_diff.h). Both drawings are scaled by one power of two
// (exact) so that every coordinate is below 1 in magnitude: no length, difference or square
// overflows, whatever the coordinates (1e300 px included). Segments present in both drawings
// are matched exactly; the others are measured against the segment index of the other
// drawing: the share within the match distance exactly (intervals, not samples), the
// Hausdorff distance by halving each segment only where a bound says the largest distance may
// still be more than one floor step above the largest found.
#include "export/svg_diff.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/limits.h"
#include "core/tolerances.h"
#include "export/svg_diff_index.h"

namespace inkline {
namespace {

using namespace diff_detail;
using Polylines = std::vector<std::vector<glm::dvec2>>;

// Beyond every distance between points of the scaled drawings, (-1, 1)²: larger match
// distances and steps are held at this (so that they stay finite).
constexpr double kBeyondDrawing = 8.0;

// The scaled drawings: coordinates times 2^-exponent.
struct Scale {
  int exponent = 0;
  glm::dvec2 in(glm::dvec2 p) const { return {std::ldexp(p.x, -exponent), std::ldexp(p.y, -exponent)}; }
  double in(double px) const { return std::min(std::ldexp(px, -exponent), kBeyondDrawing); }
  double out(double v) const { return std::ldexp(v, exponent); }
};

std::vector<Seg> segments(const Polylines& lines, const Scale& scale) {
  size_t n = 0;
  for (const auto& l : lines) n += std::max<size_t>(l.size(), 2) - 1;
  std::vector<Seg> segs;
  segs.reserve(n);
  for (const auto& l : lines) {
    if (l.size() == 1) segs.push_back(make_seg(scale.in(l[0]), scale.in(l[0])));
    for (size_t i = 0; i + 1 < l.size(); ++i) segs.push_back(make_seg(scale.in(l[i]), scale.in(l[i + 1])));
  }
  return segs;
}

// The largest distance found so far from one drawing to the other (both ways), how many
// points were measured, and what is good enough: a point whose search finds a segment within
// a slack of the largest found is not searched further, since it cannot raise the largest by
// more than the promised accuracy. The slack is tol::kDiffHausdorffRel of the largest, at least
// `least` (half of tol::kDiffFloorStepPx, or the rounding floor), at most half a step. The
// largest is raised only by nearest distances, so it never exceeds the truth. The last point
// measured is remembered: neighbouring segments share an end.
struct Farthest {
  double step;   // the floor step (scaled)
  double least;  // the least slack (scaled)
  double dist = 0.0;
  size_t samples = 0;
  glm::dvec2 last_point{NAN};
  SegmentIndex::Hit last_hit{INFINITY, 0};  // a segment of the drawing measured against

  void restart() {  // before measuring against another drawing
    last_point = glm::dvec2(NAN);
    last_hit = {INFINITY, 0};
  }

  // Near segments h0, h1 (or the last hit when none) are tried first.
  SegmentIndex::Hit measure(const SegmentIndex& to, glm::dvec2 p, const SegmentIndex::Hit* h0 = nullptr,
                            const SegmentIndex::Hit* h1 = nullptr) {
    if (p == last_point) return last_hit;
    const double enough = dist + std::min(step / 2, std::max(dist * tol::kDiffHausdorffRel, least));
    const SegmentIndex::Hit h = h0 ? to.nearest(p, enough, {h0->seg, h1->seg}) : to.nearest(p, enough, {last_hit.seg});
    ++samples;
    if (h.exact) dist = std::max(dist, h.dist);
    last_point = p;
    last_hit = h;
    return h;
  }
};

// Raises far.dist to within far.step of the largest distance from s to `to`, given the nearest
// segments h0, h1 found at its ends. The distance to one segment is convex along s, so on a
// span it is at most the larger of its values at the span's ends, for the nearest segments
// found there (and for `whole`, within r of all of s); and it moves at most as fast as the
// point (so at most the mean of the ends plus half the span). Spans whose bound is within
// `step` of the largest found are done, the others halved. The ends' values are at most half a
// step above the largest found, so a span shorter than `step` is always done: at most
// 2 length / step + 2 points per segment.
void farthest_along(const Seg& s, double len, SegmentIndex::Hit h0, SegmentIndex::Hit h1, int64_t whole,
                    const SegmentIndex& to, Farthest& far) {
  auto at = [&](double t) { return t == 1.0 ? s.b : s.a + (s.b - s.a) * t; };
  auto bound = [&](uint32_t k, glm::dvec2 p, glm::dvec2 q) {
    return std::max(distance(p, to.seg(k)), distance(q, to.seg(k)));
  };
  struct Span {
    double t0, t1;
    SegmentIndex::Hit h0, h1;
  };
  std::vector<Span> spans{{0.0, 1.0, h0, h1}};
  while (!spans.empty()) {
    const Span sp = spans.back();
    spans.pop_back();
    const glm::dvec2 p0 = at(sp.t0), p1 = at(sp.t1);
    double u = (sp.h0.dist + sp.h1.dist + (sp.t1 - sp.t0) * len) / 2;
    u = std::min({u, bound(sp.h0.seg, p0, p1), bound(sp.h1.seg, p0, p1)});
    if (whole >= 0) u = std::min(u, bound(uint32_t(whole), p0, p1));
    if (u <= far.dist + far.step) continue;
    const double tm = (sp.t0 + sp.t1) / 2;
    const SegmentIndex::Hit hm = far.measure(to, at(tm), &sp.h0, &sp.h1);
    spans.push_back({tm, sp.t1, hm, sp.h1});
    spans.push_back({sp.t0, tm, sp.h0, hm});
  }
}

struct Shares {
  double within = 0.0, total = 0.0;  // scaled lengths
};

// The work allowed to the queries of both indexes (limits::kMaxDiffTestsPerSegment).
struct Budget {
  const SegmentIndex &a, &b;
  uint64_t tests = limits::kDiffTestsBase + limits::kMaxDiffTestsPerSegment * (a.size() + b.size());

  void check() const {
    if (a.tests() + b.tests() > tests)
      throw InputError("inkline diff: the drawings overlap too densely to compare (more than " +
                       std::to_string(tests) + " segment tests, " +
                       std::to_string(limits::kMaxDiffTestsPerSegment) + " per segment)");
  }
};

// The length of `from` within r of `to`, and the Hausdorff distance from `from` to `to` into far.
Shares directed(const SegmentIndex& from, const SegmentIndex& to, double r, const Budget& budget, Farthest& far) {
  Shares sh;
  far.restart();
  for (uint32_t k = 0; k < from.size(); ++k) {  // in tree order, so that the last hit is near
    budget.check();
    const Seg& s = from.seg(k);
    const double len = glm::length(s.b - s.a), weighted = len * from.count(k);
    sh.total += weighted;
    if (to.size() == 0) continue;
    if (to.contains(s)) {  // the same segment: all of it at distance 0
      sh.within += weighted;
      continue;
    }
    const SegmentIndex::Hit h0 = far.measure(to, s.a);
    if (len == 0.0) continue;
    const SegmentIndex::Hit h1 = far.measure(to, s.b);
    // The segments nearest to the ends usually cover all of s: no need to look for others.
    auto whole = [&](uint32_t j) {
      const glm::dvec2 iv = within_interval(s, to.seg(j), r);
      return iv.x <= 0.0 && iv.y >= 1.0;
    };
    SegmentIndex::Coverage c{1.0, whole(h0.seg) ? int64_t(h0.seg) : whole(h1.seg) ? int64_t(h1.seg) : -1};
    if (c.whole < 0) c = to.cover(s, r);
    sh.within += c.share == 1.0 ? weighted : weighted * c.share;  // exactly the length when all within
    farthest_along(s, len, h0, h1, c.whole, to, far);
  }
  return sh;
}

double largest_coordinate(const Polylines& lines) {
  double m = 0.0;
  for (const auto& l : lines)
    for (glm::dvec2 p : l) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InputError("inkline diff: a non-finite coordinate");
      m = std::max({m, std::abs(p.x), std::abs(p.y)});
    }
  return m;
}

}  // namespace

DiffResult diff_polylines(const Polylines& a, const Polylines& b, const DiffOptions& opt) {
  DiffResult r;
  const double largest = std::max(largest_coordinate(a), largest_coordinate(b));
  Scale scale;
  std::frexp(largest, &scale.exponent);  // largest · 2^-exponent in [0.5, 1)
  const double floor_px = std::max(tol::kDiffSamePx, tol::kDiffSameRel * largest);
  r.tol_used_px = opt.tol_px > floor_px ? opt.tol_px : floor_px;
  r.tol_clamped = opt.tol_px > 0.0 && opt.tol_px < floor_px;
  const double match = scale.in(r.tol_used_px);
  const double step = scale.in(std::max(tol::kDiffFloorStepPx, tol::kDiffFloorStepRel * largest));

  const SegmentIndex ia(segments(a, scale)), ib(segments(b, scale));
  const Budget budget{ia, ib};
  Farthest far{step, scale.in(std::max(tol::kDiffFloorStepPx / 2, floor_px))};
  const Shares p = directed(ia, ib, match, budget, far);
  const Shares q = directed(ib, ia, match, budget, far);
  r.precision = p.total > 0 ? p.within / p.total : 1.0;
  r.recall = q.total > 0 ? q.within / q.total : 1.0;
  r.f1 = r.precision + r.recall > 0 ? 2 * r.precision * r.recall / (r.precision + r.recall) : 0.0;
  r.hausdorff = a.empty() != b.empty() ? INFINITY : scale.out(far.dist);
  r.samples = far.samples;
  r.length_a = scale.out(p.total);
  r.length_b = scale.out(q.total);
  r.paths_a = a.size();
  r.paths_b = b.size();
  for (const auto& l : a) r.points_a += l.size();
  for (const auto& l : b) r.points_b += l.size();
  r.pass = r.precision >= opt.min_score && r.recall >= opt.min_score;
  return r;
}

DiffResult diff_geometry(const SvgGeometry& a, const SvgGeometry& b, const DiffOptions& opt) {
  DiffResult r = diff_polylines(a.polylines, b.polylines, opt);
  r.paths_a = a.paths;
  r.paths_b = b.paths;
  return r;
}

namespace {
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}
}  // namespace

std::string diff_json(const DiffResult& r, const DiffOptions& opt) {
  std::ostringstream o;
  o << "{\"precision\": " << num(r.precision) << ", \"recall\": " << num(r.recall)
    << ", \"f1\": " << num(r.f1) << ", \"hausdorff_px\": " << num(r.hausdorff)
    << ", \"tol_px\": " << num(opt.tol_px) << ", \"tol_used_px\": " << num(r.tol_used_px)
    << ", \"tol_clamped\": " << (r.tol_clamped ? "true" : "false") << ", \"min\": " << num(opt.min_score)
    << ", \"pass\": " << (r.pass ? "true" : "false") << ", \"length_a_px\": " << num(r.length_a)
    << ", \"length_b_px\": " << num(r.length_b) << ", \"paths_a\": " << r.paths_a
    << ", \"paths_b\": " << r.paths_b << ", \"points_a\": " << r.points_a
    << ", \"points_b\": " << r.points_b << ", \"samples\": " << r.samples << "}\n";
  return o.str();
}

std::string diff_text(const DiffResult& r, const DiffOptions& opt) {
  std::ostringstream o;
  const std::string tol = num(r.tol_clamped ? r.tol_used_px : opt.tol_px);
  if (r.tol_clamped)
    o << "note      --tol " << num(opt.tol_px) << " px is below the floor " << num(r.tol_used_px)
      << " px (the rounding of these coordinates): " << num(r.tol_used_px) << " px used\n";
  o << "precision " << num(r.precision) << " (share of A within " << tol << " px of B)\n"
    << "recall    " << num(r.recall) << " (share of B within " << tol << " px of A)\n"
    << "hausdorff " << (std::isfinite(r.hausdorff) ? num(r.hausdorff) + " px" : "inf") << "\n"
    << "paths     " << r.paths_a << " / " << r.paths_b << ", points " << r.points_a << " / "
    << r.points_b << "\n"
    << (r.pass ? "same" : "different") << " (both at least " << num(opt.min_score) << ": "
    << (r.pass ? "yes" : "no") << ")\n";
  return o.str();
}

}  // namespace inkline
