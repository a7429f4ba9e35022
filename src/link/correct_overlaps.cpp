#include "link/correct_overlaps.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/math.h"
#include "core/tolerances.h"
#include "geom/predicates.h"

namespace inkline {
namespace {

double length(const Segment& s) { return glm::length(s.b - s.a); }

// Angle between the lines of u and v (direction ignored) is below max_rad.
bool nearly_parallel(glm::dvec2 u, glm::dvec2 v, double max_rad) {
  const double cross = u.x * v.y - u.y * v.x, dot = u.x * v.x + u.y * v.y;
  return std::atan2(std::fabs(cross), std::fabs(dot)) < max_rad;
}

glm::dvec2 end(const Segment& s, int which) { return which == 0 ? s.a : s.b; }

double distance_to(glm::dvec2 p, const Segment& s) { return distance_to_segment(p, s.a, s.b); }

}  // namespace

CorrectedSegments correct_overlaps(std::vector<Segment> segs, const LinkOptions& opt) {
  CorrectedSegments out;
  const size_t n = segs.size();
  std::vector<uint8_t> alive(n, 1);
  for (size_t i = 0; i < n; ++i)
    if (segs[i].a == segs[i].b) alive[i] = 0, ++out.eliminated;  // zero length: dropped

  // Candidate pairs: adjacent segments, one's edge met on the other's probes.
  std::vector<std::pair<uint32_t, uint32_t>> by_edge;  // (edge, segment)
  by_edge.reserve(n);
  for (size_t i = 0; i < n; ++i) by_edge.emplace_back(segs[i].edge, uint32_t(i));
  std::sort(by_edge.begin(), by_edge.end());
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  for (size_t i = 0; i < n; ++i)
    for (uint32_t e : segs[i].neighbours) {
      auto it = std::lower_bound(by_edge.begin(), by_edge.end(), std::make_pair(e, 0u));
      for (; it != by_edge.end() && it->first == e; ++it)
        if (it->second != i) pairs.emplace_back(std::min(uint32_t(i), it->second), std::max(uint32_t(i), it->second));
    }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  const double max_rad = radians(opt.merge_angle_deg);
  // Within reach: a correction leaves every point of the segments within this of what stays.
  const double reach = opt.absorb_px > 0.0 ? opt.absorb_px : INFINITY;
  for (int pass = 0; pass < tol::kOverlapMaxPasses; ++pass) {
    bool changed = false;
    for (auto [i, j] : pairs) {
      if (!alive[i] || !alive[j]) continue;
      if (!nearly_parallel(segs[i].b - segs[i].a, segs[j].b - segs[j].a, max_rad)) continue;
      // L is the longer one (the lower index on a tie), s the shorter.
      const bool i_longer = length(segs[i]) >= length(segs[j]);
      const uint32_t li = i_longer ? i : j, si = i_longer ? j : i;
      Segment& L = segs[li];
      Segment& s = segs[si];

      // Along a longer one: eliminated (Figure 4b).
      if (geom::projects_inside_closed(s.a, L.a, L.b) && geom::projects_inside_closed(s.b, L.a, L.b)) {
        if (distance_to(s.a, L) > reach || distance_to(s.b, L) > reach) continue;  // a line beside L
        alive[si] = 0;
        ++out.eliminated;
        changed = true;
        continue;
      }
      // Overlapping at their ends: meet at the midpoint (Figure 4a).
      const bool in_a = geom::projects_strictly_inside(s.a, L.a, L.b);
      const bool in_b = geom::projects_strictly_inside(s.b, L.a, L.b);
      if (in_a == in_b) continue;  // no endpoint inside: no overlap
      const int s_end = in_a ? 0 : 1;
      const glm::dvec2 outside = end(s, 1 - s_end);
      // The longer one's end lying between s's inside and outside endpoints.
      const int l_end = geom::projects_inside_closed(outside, L.a, L.b) ? -1
                        : (geom::dot_sign(L.a, outside, L.b) < 0 ? 0 : 1);
      if (l_end < 0) continue;  // cannot happen: `outside` projects beyond L
      if (distance_to(end(s, s_end), L) > reach || distance_to(end(L, l_end), s) > reach) continue;
      const glm::dvec2 m = (end(s, s_end) + end(L, l_end)) * 0.5;
      move_segment_end(s, s_end, m);
      move_segment_end(L, l_end, m);
      ++out.merged;
      changed = true;
      for (uint32_t k : {si, li})
        if (segs[k].a == segs[k].b) alive[k] = 0, ++out.eliminated;
    }
    if (!changed) break;
  }

  for (size_t i = 0; i < n; ++i)
    if (alive[i]) out.segments.push_back(std::move(segs[i]));
  return out;
}

}  // namespace inkline
