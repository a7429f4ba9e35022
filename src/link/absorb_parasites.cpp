#include "link/absorb_parasites.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <map>
#include <utility>

#include "core/tolerances.h"

namespace inkline {
namespace {

constexpr double kCellPx = tol::kAbsorbCellPx;

using Piece = std::pair<glm::dvec2, glm::dvec2>;

struct Interval {
  double lo = 1.0, hi = 0.0;  // empty when lo > hi
  bool empty() const { return lo > hi; }
};

Interval meet(Interval x, Interval y) { return {std::max(x.lo, y.lo), std::min(x.hi, y.hi)}; }
Interval hull(Interval x, Interval y) {
  if (x.empty()) return y;
  if (y.empty()) return x;
  return {std::min(x.lo, y.lo), std::max(x.hi, y.hi)};
}

constexpr Interval kAll{-INFINITY, INFINITY};

// {t : |a + t d - c| <= r}.
Interval in_disk(glm::dvec2 a, glm::dvec2 d, glm::dvec2 c, double r) {
  const glm::dvec2 w = a - c;
  const double A = glm::dot(d, d), B = glm::dot(w, d), C = glm::dot(w, w) - r * r;
  if (A == 0.0) return C <= 0.0 ? kAll : Interval{};
  const double disc = B * B - A * C;
  if (disc < 0.0) return {};
  const double s = std::sqrt(disc);
  return {(-B - s) / A, (-B + s) / A};
}

// {t : lo <= k + t m <= hi}.
Interval in_band(double k, double m, double lo, double hi) {
  if (m == 0.0) return k >= lo && k <= hi ? kAll : Interval{};
  const double t0 = (lo - k) / m, t1 = (hi - k) / m;
  return {std::min(t0, t1), std::max(t0, t1)};
}

// A kept piece pq with its frame, computed once: the unit vector along it and across it.
struct Kept {
  glm::dvec2 p{0.0}, q{0.0}, along{0.0}, across{0.0};
  double len = 0.0;
  explicit Kept(const Piece& piece) : p(piece.first), q(piece.second) {
    len = glm::length(q - p);
    if (len > 0.0) along = (q - p) / len, across = glm::dvec2(-along.y, along.x);
  }
};

// {t : a + t d projects onto pq (closed) at most r from it}: the rectangle beside pq.
Interval beside(glm::dvec2 a, glm::dvec2 d, const Kept& k, double r) {
  if (!(k.len > 0.0)) return {};
  const glm::dvec2 w = a - k.p;
  return meet(in_band(glm::dot(w, k.along), glm::dot(d, k.along), 0.0, k.len),
              in_band(glm::dot(w, k.across), glm::dot(d, k.across), -r, r));
}

// {t : dist(a + t d, pq) <= r}: the capsule is convex, so this is the hull of the line's
// meetings with its two end disks and the rectangle between them.
Interval in_capsule(glm::dvec2 a, glm::dvec2 d, const Kept& k, double r) {
  return hull(hull(in_disk(a, d, k.p, r), in_disk(a, d, k.q, r)), beside(a, d, k, r));
}

/// Kept pieces, listed in the cells of a dense grid over the box `lo`–`hi` (every piece
/// lies inside it) that the piece widened by the reach can touch. The cells are at least
/// kCellPx a side and grow with the box so that there are at most a few per piece: memory
/// and time stay linear in the pieces' count and length, whatever the image size.
class KeptGrid {
 public:
  KeptGrid(glm::dvec2 lo, glm::dvec2 hi, double reach, size_t pieces)
      : reach_(reach), lo_(lo - reach), cell_(cell_side(hi - lo + 2 * reach, pieces)),
        nx_(int64_t(std::floor((hi.x - lo.x + 2 * reach) / cell_)) + 1),
        ny_(int64_t(std::floor((hi.y - lo.y + 2 * reach) / cell_)) + 1),
        head_(size_t(nx_ * ny_), -1) {}
  void add(const Piece& p) {
    const int32_t id = int32_t(pieces_.size());
    pieces_.emplace_back(p);
    for_cells(p, [&](size_t cell) {
      entries_.push_back({id, head_[cell]});
      head_[cell] = int32_t(entries_.size() - 1);
    });
  }
  // Whether every point of s lies within the reach of kept pieces: beside them
  // (round_ends false) or within the reach of any of their points (true).
  bool covers(const Piece& s, bool round_ends) {
    near_.clear();
    for_cells(s, [&](size_t cell) {
      for (int32_t k = head_[cell]; k >= 0; k = entries_[size_t(k)].next) near_.push_back(entries_[size_t(k)].piece);
    });
    std::sort(near_.begin(), near_.end());
    near_.erase(std::unique(near_.begin(), near_.end()), near_.end());
    const glm::dvec2 d = s.second - s.first;
    cover_.clear();
    for (int32_t k : near_) {
      const Kept& K = pieces_[size_t(k)];
      const Interval c = meet(round_ends ? in_capsule(s.first, d, K, reach_) : beside(s.first, d, K, reach_),
                              Interval{0.0, 1.0});
      if (!c.empty()) cover_.push_back(c);
    }
    std::sort(cover_.begin(), cover_.end(), [](Interval x, Interval y) { return x.lo < y.lo; });
    double reached = 0.0;  // [0, reached] is covered
    for (const Interval& c : cover_) {
      if (c.lo > reached) return false;
      reached = std::max(reached, c.hi);
      if (reached >= 1.0) return true;
    }
    return false;
  }

 private:
  // At least kCellPx, and large enough for at most about kCellsPerPiece cells per piece
  // (also when the box is a thin strip).
  static double cell_side(glm::dvec2 extent, size_t pieces) {
    constexpr double kCellsPerPiece = 4.0;
    const double cells = std::max(1024.0, kCellsPerPiece * double(pieces));
    return std::max({kCellPx, std::sqrt(extent.x * extent.y / cells), std::max(extent.x, extent.y) / cells});
  }
  // Calls f on every cell within the reach of p (and a few more): column by column, the
  // cells beside the part of p whose x lies in the column widened by the reach.
  template <class F>
  void for_cells(const Piece& p, F&& f) const {
    const double r = reach_ * (1.0 + 1e-9) + cell_ * 1e-9;  // never short by rounding
    auto cell = [&](double v, double lo, int64_t n) {
      return std::clamp(int64_t(std::floor((v - lo) / cell_)), int64_t(0), n - 1);
    };
    const glm::dvec2 a = p.first, d = p.second - p.first;
    const int64_t x0 = cell(std::min(a.x, p.second.x) - r, lo_.x, nx_);
    const int64_t x1 = cell(std::max(a.x, p.second.x) + r, lo_.x, nx_);
    for (int64_t x = x0; x <= x1; ++x) {
      double t0 = 0.0, t1 = 1.0;
      if (d.x != 0.0 && x0 != x1) {
        const double c0 = lo_.x + double(x) * cell_ - r, c1 = c0 + cell_ + 2.0 * r;
        const double ta = (c0 - a.x) / d.x, tb = (c1 - a.x) / d.x;
        t0 = std::max(0.0, std::min(ta, tb));
        t1 = std::min(1.0, std::max(ta, tb));
        if (t0 > t1) continue;
      }
      const double ya = a.y + t0 * d.y, yb = a.y + t1 * d.y;
      const int64_t y0 = cell(std::min(ya, yb) - r, lo_.y, ny_), y1 = cell(std::max(ya, yb) + r, lo_.y, ny_);
      for (int64_t y = y0; y <= y1; ++y) f(size_t(y * nx_ + x));
    }
  }
  double reach_;
  glm::dvec2 lo_;
  double cell_;
  int64_t nx_, ny_;
  std::vector<Kept> pieces_;
  // Each cell's pieces as a list threaded through one array (no allocation per cell):
  // head_[cell] is its latest entry, −1 when empty.
  struct Entry {
    int32_t piece, next;
  };
  std::vector<int32_t> head_;
  std::vector<Entry> entries_;
  std::vector<int32_t> near_;    // scratch
  std::vector<Interval> cover_;  // scratch
};

/// Segments or paths: item i is pieces[first[i] .. first[i + 1]), of scene mesh mesh[i] and
/// total length length[i].
struct Items {
  std::vector<Piece> pieces;
  std::vector<size_t> first{0};
  std::vector<uint32_t> mesh;
  std::vector<double> length;
  size_t size() const { return mesh.size(); }
  void close_item(uint32_t m) {
    double len = 0.0;
    for (size_t k = first.back(); k < pieces.size(); ++k) len += glm::length(pieces[k].second - pieces[k].first);
    first.push_back(pieces.size());
    mesh.push_back(m);
    length.push_back(len);
  }
};

// Keep flags: items longest first (stable), each kept unless all its pieces are covered by
// the pieces of items of its mesh kept before it.
std::vector<uint8_t> absorb(const Items& items, double reach, bool round_ends) {
  std::vector<uint8_t> keep(items.size(), 1);
  if (!(reach > 0.0) || items.pieces.empty()) return keep;
  std::vector<int32_t> order(items.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int32_t x, int32_t y) { return items.length[size_t(x)] > items.length[size_t(y)]; });
  glm::dvec2 lo(INFINITY), hi(-INFINITY);
  for (const Piece& p : items.pieces) lo = glm::min(lo, glm::min(p.first, p.second)), hi = glm::max(hi, glm::max(p.first, p.second));
  std::map<uint32_t, KeptGrid> grids;  // per scene mesh
  for (int32_t i : order) {
    const size_t b = items.first[size_t(i)], e = items.first[size_t(i) + 1];
    KeptGrid& grid =
        grids.try_emplace(items.mesh[size_t(i)], lo, hi, reach, items.pieces.size()).first->second;
    bool covered = b < e;
    for (size_t k = b; k < e && covered; ++k) covered = grid.covers(items.pieces[k], round_ends);
    if (covered) {
      keep[size_t(i)] = 0;
      continue;
    }
    for (size_t k = b; k < e; ++k) grid.add(items.pieces[k]);
  }
  return keep;
}

}  // namespace

AbsorbedSegments absorb_parasites(std::vector<Segment> segs, const std::vector<uint32_t>& edge_mesh,
                                  double reach) {
  Items items;
  items.pieces.reserve(segs.size());
  for (const Segment& s : segs) {
    items.pieces.emplace_back(s.a, s.b);
    items.close_item(s.edge < edge_mesh.size() ? edge_mesh[s.edge] : 0u);
  }
  const std::vector<uint8_t> keep = absorb(items, reach, /*round_ends=*/false);
  AbsorbedSegments out;
  for (size_t i = 0; i < segs.size(); ++i)
    if (keep[i]) out.segments.push_back(std::move(segs[i]));
    else ++out.absorbed;
  return out;
}

size_t absorb_parasite_paths(std::vector<Path>& paths, double reach) {
  Items items;
  for (const Path& p : paths) {
    const std::vector<glm::dvec2>& pt = p.points;
    for (size_t k = 1; k < pt.size(); ++k) items.pieces.emplace_back(pt[k - 1], pt[k]);
    if (p.closed && pt.size() > 2) items.pieces.emplace_back(pt.back(), pt.front());
    if (pt.size() == 1) items.pieces.emplace_back(pt[0], pt[0]);
    items.close_item(p.mesh);
  }
  const std::vector<uint8_t> keep = absorb(items, reach, /*round_ends=*/true);
  size_t removed = 0, w = 0;
  for (size_t i = 0; i < paths.size(); ++i) {
    if (!keep[i]) {
      ++removed;
      continue;
    }
    if (w != i) paths[w] = std::move(paths[i]);
    ++w;
  }
  paths.resize(w);
  return removed;
}

}  // namespace inkline
