#include "link/link_checks.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "geom/predicates.h"
#include "support/scenes.h"

namespace inkline::test {
namespace {

using Piece = std::pair<glm::dvec2, glm::dvec2>;

double dist_to_piece(glm::dvec2 p, const Piece& s) {
  const glm::dvec2 d = s.second - s.first;
  const double dd = glm::dot(d, d);
  const double t = dd > 0 ? std::clamp(glm::dot(p - s.first, d) / dd, 0.0, 1.0) : 0.0;
  return glm::length(s.first + d * t - p);
}

double max_distance(const std::vector<Piece>& from, const std::vector<Piece>& to) {
  double worst = 0.0;
  for (const Piece& f : from)
    for (glm::dvec2 q : sample_segment(f.first, f.second, 0.25)) {
      double best = INFINITY;
      for (const Piece& t : to) best = std::min(best, dist_to_piece(q, t));
      worst = std::max(worst, best);
    }
  return worst;
}

std::vector<Piece> all_pieces(const std::vector<Path>& paths) {
  std::vector<Piece> out;
  for (const Path& p : paths)
    for (const Piece& s : pieces(p)) out.push_back(s);
  return out;
}

std::vector<Piece> all_pieces(const std::vector<Segment>& segs) {
  std::vector<Piece> out;
  for (const Segment& s : segs) out.emplace_back(s.a, s.b);
  return out;
}

}  // namespace

Segment segment(glm::dvec2 a, glm::dvec2 b, uint32_t edge) {
  Segment s;
  s.a = a;
  s.b = b;
  s.edge = edge;
  s.kind = EdgeKind::Silhouette;
  return s;
}

std::vector<Piece> pieces(const Path& p) {
  std::vector<Piece> out;
  for (size_t i = 1; i < p.points.size(); ++i) out.emplace_back(p.points[i - 1], p.points[i]);
  if (p.closed && p.points.size() > 2) out.emplace_back(p.points.back(), p.points.front());
  if (p.points.size() == 1) out.emplace_back(p.points[0], p.points[0]);
  return out;
}

double max_distance(const std::vector<Segment>& segs, const std::vector<Path>& paths) {
  return max_distance(all_pieces(segs), all_pieces(paths));
}

double max_distance(const std::vector<Path>& paths, const std::vector<Segment>& segs) {
  return max_distance(all_pieces(paths), all_pieces(segs));
}

double longest_overlap(const std::vector<Path>& paths, bool exact, double parallel_deg) {
  const double max_rad = parallel_deg * kPi / 180.0;
  double longest = 0.0;
  for (size_t i = 0; i < paths.size(); ++i)
    for (size_t j = i + 1; j < paths.size(); ++j)
      for (const Piece& a : pieces(paths[i]))
        for (const Piece& b : pieces(paths[j])) {
          const glm::dvec2 u = a.second - a.first, v = b.second - b.first;
          const double lu = glm::length(u), lv = glm::length(v);
          if (lu == 0 || lv == 0) continue;
          // Overlap of b's projection with a, as parameters along a.
          const double t0 = glm::dot(b.first - a.first, u) / (lu * lu);
          const double t1 = glm::dot(b.second - a.first, u) / (lu * lu);
          const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(1.0, std::max(t0, t1));
          if (exact) {
            if (geom::segments_overlap_collinearly(a.first, a.second, b.first, b.second))
              longest = std::max(longest, (hi - lo) * lu);
            continue;
          }
          if (hi <= lo) continue;
          const double angle = std::atan2(std::fabs(u.x * v.y - u.y * v.x), std::fabs(glm::dot(u, v)));
          if (angle >= max_rad) continue;
          // The stretch of the overlap within 1 px of b, sampled every 0.05 px.
          const int n = std::max(1, int(std::ceil((hi - lo) * lu / 0.05)));
          int near = 0;
          for (int k = 0; k <= n; ++k)
            if (dist_to_piece(a.first + u * (lo + (hi - lo) * k / n), b) <= 1.0) ++near;
          longest = std::max(longest, (hi - lo) * lu * std::max(0, near - 1) / n);
        }
  return longest;
}

}  // namespace inkline::test
