#include "link/hidden_paths.h"

#include <algorithm>
#include <cmath>

#include "core/tolerances.h"
#include "link/chain_segments.h"

namespace inkline {
namespace {

// The visible segments, indexed by a grid of square cells.
class SegmentGrid {
 public:
  SegmentGrid(const std::vector<Path>& paths, double reach) : reach_(reach) {
    glm::dvec2 lo(INFINITY), hi(-INFINITY);
    for (const std::vector<glm::dvec2>& line : path_polylines(paths))
      for (size_t i = 0; i + 1 < line.size(); ++i) {
        if (!std::isfinite(line[i].x + line[i].y + line[i + 1].x + line[i + 1].y)) continue;
        a_.push_back(line[i]);
        b_.push_back(line[i + 1]);
        lo = glm::min(lo, glm::min(line[i], line[i + 1]));
        hi = glm::max(hi, glm::max(line[i], line[i + 1]));
      }
    if (a_.empty()) return;
    origin_ = lo - glm::dvec2(reach);
    const glm::dvec2 size = hi - lo + glm::dvec2(2 * reach);
    // About as many cells as segments, none smaller than 4 px.
    cell_ = std::max({4.0, std::sqrt(size.x * size.y / double(a_.size())), 2 * reach});
    nx_ = std::max(1, int(std::ceil(size.x / cell_)));
    ny_ = std::max(1, int(std::ceil(size.y / cell_)));
    start_.assign(size_t(nx_) * ny_ + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<uint32_t> fill;
      if (pass == 1) {
        for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        items_.resize(start_.back());
        fill.assign(start_.begin(), start_.end() - 1);
      }
      for (size_t k = 0; k < a_.size(); ++k)
        cells(glm::min(a_[k], b_[k]), glm::max(a_[k], b_[k]), [&](size_t c) {
          if (pass == 0) ++start_[c + 1];
          else items_[fill[c]++] = uint32_t(k);
        });
    }
    stamp_.assign(a_.size(), 0);
  }

  // Calls f(a, b) once for every visible segment whose cells meet the box [lo, hi] widened
  // by the reach.
  template <class F>
  void near(glm::dvec2 lo, glm::dvec2 hi, F&& f) {
    if (a_.empty()) return;
    ++query_;
    cells(lo, hi, [&](size_t c) {
      for (uint32_t i = start_[c]; i < start_[c + 1]; ++i) {
        const uint32_t k = items_[i];
        if (stamp_[k] == query_) continue;
        stamp_[k] = query_;
        f(a_[k], b_[k]);
      }
    });
  }

 private:
  template <class F>
  void cells(glm::dvec2 lo, glm::dvec2 hi, F&& f) const {
    auto ix = [&](double x) { return std::clamp(int(std::floor((x - origin_.x) / cell_)), 0, nx_ - 1); };
    auto iy = [&](double y) { return std::clamp(int(std::floor((y - origin_.y) / cell_)), 0, ny_ - 1); };
    for (int y = iy(lo.y - reach_); y <= iy(hi.y + reach_); ++y)
      for (int x = ix(lo.x - reach_); x <= ix(hi.x + reach_); ++x) f(size_t(y) * nx_ + x);
  }

  double reach_;
  std::vector<glm::dvec2> a_, b_;
  glm::dvec2 origin_{0.0};
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<uint32_t> start_, items_, stamp_;
  uint32_t query_ = 0;
};

// [lo, hi] of u where |p + u d - c|^2 <= r^2; false when empty.
bool disk_interval(glm::dvec2 p, glm::dvec2 d, glm::dvec2 c, double r, double& lo, double& hi) {
  const glm::dvec2 w = p - c;
  const double A = glm::dot(d, d), B = glm::dot(w, d), C = glm::dot(w, w) - r * r;
  const double disc = B * B - A * C;
  if (!(A > 0.0) || disc < 0.0) return false;
  const double s = std::sqrt(disc);
  lo = (-B - s) / A, hi = (-B + s) / A;
  return true;
}

// Intersects [lo, hi] with { u : a u + b in [m, M] }; false when empty.
bool slab(double a, double b, double m, double M, double& lo, double& hi) {
  if (a == 0.0) return b >= m && b <= M;
  double u0 = (m - b) / a, u1 = (M - b) / a;
  if (u0 > u1) std::swap(u0, u1);
  lo = std::max(lo, u0), hi = std::min(hi, u1);
  return lo <= hi;
}

}  // namespace

bool capsule_interval(glm::dvec2 p, glm::dvec2 q, glm::dvec2 a, glm::dvec2 b, double r, double& lo,
                      double& hi) {
  const glm::dvec2 d = q - p, ab = b - a;
  if (d == glm::dvec2(0.0)) return false;  // a point piece: no length to cover
  double l = INFINITY, h = -INFINITY;
  auto take = [&](double x, double y) { l = std::min(l, x), h = std::max(h, y); };
  double x, y;
  if (disk_interval(p, d, a, r, x, y)) take(x, y);
  if (disk_interval(p, d, b, r, x, y)) take(x, y);
  const double L = glm::length(ab);
  if (L > 0.0) {  // the rectangle beside the segment
    const glm::dvec2 t = ab / L, n(-t.y, t.x);
    x = -INFINITY, y = INFINITY;
    if (slab(glm::dot(d, t), glm::dot(p - a, t), 0.0, L, x, y) &&
        slab(glm::dot(d, n), glm::dot(p - a, n), -r, r, x, y))
      take(x, y);
  }
  lo = std::max(l, 0.0), hi = std::min(h, 1.0);
  return lo < hi;
}

HiddenPaths hidden_paths(const std::vector<Segment>& hidden, const MeshGeometry& g,
                         const std::vector<Path>& visible, double max_angle_deg) {
  HiddenPaths out;
  const double r = tol::kHiddenOnVisiblePx;
  SegmentGrid grid(visible, r);
  std::vector<std::pair<double, double>> covered;
  for (const Path& p : chain_segments(hidden, g, max_angle_deg)) {
    const size_t n = p.points.size();
    if (n < 2) continue;
    const size_t pieces = p.closed && n > 2 ? n : n - 1;
    std::vector<Path> parts;  // what is kept of p, in order
    bool open = false;        // the last part reaches the end of the last piece walked
    for (size_t i = 0; i < pieces; ++i) {
      const size_t j = (i + 1) % n;
      const glm::dvec2 P = p.points[i], Q = p.points[j];
      const double zP = p.depth[i], zQ = p.depth[j];
      covered.clear();
      grid.near(glm::min(P, Q), glm::max(P, Q), [&](glm::dvec2 a, glm::dvec2 b) {
        double lo, hi;
        if (capsule_interval(P, Q, a, b, r, lo, hi)) covered.emplace_back(lo, hi);
      });
      std::sort(covered.begin(), covered.end());
      const double len = glm::length(Q - P);
      auto keep = [&](double u0, double u1) {
        if (!(u1 > u0)) return;
        const glm::dvec2 A = u0 == 0.0 ? P : P + (Q - P) * u0, B = u1 == 1.0 ? Q : P + (Q - P) * u1;
        const double zA = zP + (zQ - zP) * u0, zB = zP + (zQ - zP) * u1;
        if (!(open && u0 == 0.0)) {
          parts.emplace_back();
          parts.back().kind = p.kind, parts.back().mesh = p.mesh;
          parts.back().points.push_back(A), parts.back().depth.push_back(zA);
        }
        parts.back().points.push_back(B), parts.back().depth.push_back(zB);
        open = u1 == 1.0;
      };
      double from = 0.0;
      bool any_kept = false;
      for (const auto& [lo, hi] : covered) {
        if (lo > from) keep(from, lo), any_kept = true, from = lo;
        out.dropped_on_visible_px += len * (std::max(hi, from) - from);
        from = std::max(from, hi);
      }
      if (from < 1.0) keep(from, 1.0), any_kept = true;
      if (!any_kept) open = false;  // the next piece starts a new part
    }
    // A closed path: kept whole, or its last part goes on into its first.
    if (p.closed && parts.size() == 1 && open && parts[0].points.size() == pieces + 1 &&
        parts[0].points.front() == parts[0].points.back()) {
      parts[0].points.pop_back(), parts[0].depth.pop_back();
      parts[0].closed = true;
    } else if (p.closed && parts.size() > 1 && open && parts[0].points.front() == p.points[0]) {
      Path& last = parts.back();
      last.points.insert(last.points.end(), parts[0].points.begin() + 1, parts[0].points.end());
      last.depth.insert(last.depth.end(), parts[0].depth.begin() + 1, parts[0].depth.end());
      parts.erase(parts.begin());
    }
    for (Path& part : parts) {
      double L = 0.0;
      for (size_t k = 0; k + 1 < part.points.size(); ++k) L += glm::length(part.points[k + 1] - part.points[k]);
      if (part.closed) L += glm::length(part.points.front() - part.points.back());
      if (L < tol::kHiddenMinPiecePx) {
        out.dropped_on_visible_px += L;
        continue;
      }
      out.length_px += L;
      out.paths.push_back(std::move(part));
    }
  }
  return out;
}

}  // namespace inkline
