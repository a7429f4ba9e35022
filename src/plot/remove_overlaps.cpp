#include "plot/remove_overlaps.h"

#include <algorithm>
#include <cmath>

#include "geom/predicates.h"
#include "plot/segment_grid.h"

namespace inkline::plot {
namespace {

struct Seg {
  glm::dvec2 a, b;
};

// A point of a segment's line, with its exact position along the segment's dominant axis.
struct At {
  double t;
  glm::dvec2 p;
};

// Position along a -> b of a point exactly on its line: the coordinate of the dominant axis,
// signed so that it grows from a to b. Exact for collinear points (a != b).
struct Axis {
  bool x;
  double sign;
  Axis(glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 d = b - a;
    x = std::abs(d.x) >= std::abs(d.y);
    sign = (x ? d.x : d.y) > 0.0 ? 1.0 : -1.0;
  }
  double operator()(glm::dvec2 p) const { return sign * (x ? p.x : p.y); }
};

// The pieces of [a, b] not on any of the kept segments given.
std::vector<Seg> subtract(Seg s, const std::vector<Seg>& on_line) {
  const Axis axis(s.a, s.b);
  std::vector<std::pair<At, At>> pieces = {{{axis(s.a), s.a}, {axis(s.b), s.b}}};
  for (const Seg& k : on_line) {
    At c{axis(k.a), k.a}, d{axis(k.b), k.b};
    if (d.t < c.t) std::swap(c, d);
    std::vector<std::pair<At, At>> next;
    for (const auto& [u, v] : pieces) {
      if (d.t <= u.t || c.t >= v.t) {  // disjoint or touching
        next.push_back({u, v});
        continue;
      }
      if (u.t < c.t) next.push_back({u, c});
      if (d.t < v.t) next.push_back({d, v});
    }
    pieces = std::move(next);
    if (pieces.empty()) break;
  }
  std::vector<Seg> out;
  for (const auto& [u, v] : pieces) out.push_back({u.p, v.p});
  return out;
}

}  // namespace

Overlaps remove_overlaps(const std::vector<Polyline>& paths) {
  Overlaps out;
  // Every segment of positive length, in order.
  std::vector<Seg> segs;
  std::vector<double> lengths;
  glm::dvec2 lo(INFINITY), hi(-INFINITY);
  for (const Polyline& p : paths)
    for (size_t i = 0; i < p.size(); ++i) {
      lo = glm::min(lo, p[i]), hi = glm::max(hi, p[i]);
      if (i > 0 && p[i] != p[i - 1]) segs.push_back({p[i - 1], p[i]}), lengths.push_back(distance(p[i], p[i - 1]));
    }
  if (segs.empty()) {
    out.paths = paths;
    return out;
  }

  // Candidate pairs: segments sharing a grid cell. A short segment is in every cell its
  // bounding box meets (exact: a point both segments share lies in a cell of both boxes); a
  // long one in the cells its walk passes and their neighbours (the walk may round to a
  // neighbouring cell at a corner). Pieces overlapping collinearly share a point, so share
  // a cell. What is kept of a segment is a part of it, so only originals that overlap can
  // have kept pieces that do.
  // Cells two median segment lengths wide: a few long segments cannot crowd the short ones
  // into few cells (their pairs are tested cell by cell).
  std::nth_element(lengths.begin(), lengths.begin() + ptrdiff_t(lengths.size() / 2), lengths.end());
  const double median = lengths[lengths.size() / 2];
  const GridFrame grid = GridFrame::over(lo, hi, std::isfinite(median) && median > 0.0 ? 2.0 * median : 1.0);
  std::vector<std::pair<int64_t, uint32_t>> in_cell;
  for (uint32_t id = 0; id < segs.size(); ++id) {
    const Seg& s = segs[id];
    const glm::ivec2 c0 = grid.cell_of(glm::min(s.a, s.b)), c1 = grid.cell_of(glm::max(s.a, s.b));
    if (int64_t(c1.x - c0.x + 1) * (c1.y - c0.y + 1) <= 16) {
      for (int y = c0.y; y <= c1.y; ++y)
        for (int x = c0.x; x <= c1.x; ++x) in_cell.push_back({grid.key({x, y}), id});
      continue;
    }
    grid.walk(s.a, s.b, [&](int64_t key) {
      const int64_t cx = key % grid.side_x, cy = key / grid.side_x;
      for (int64_t y = std::max<int64_t>(cy - 1, 0); y <= std::min<int64_t>(cy + 1, grid.side_y - 1); ++y)
        for (int64_t x = std::max<int64_t>(cx - 1, 0); x <= std::min<int64_t>(cx + 1, grid.side_x - 1); ++x)
          in_cell.push_back({y * grid.side_x + x, id});
    });
  }
  std::sort(in_cell.begin(), in_cell.end());
  in_cell.erase(std::unique(in_cell.begin(), in_cell.end()), in_cell.end());
  std::vector<std::pair<uint32_t, uint32_t>> pairs;  // (later, earlier)
  for (size_t i = 0; i < in_cell.size();) {
    size_t j = i;
    while (j < in_cell.size() && in_cell[j].first == in_cell[i].first) ++j;
    for (size_t u = i; u < j; ++u)
      for (size_t v = u + 1; v < j; ++v) {
        const Seg &p = segs[in_cell[u].second], &q = segs[in_cell[v].second];
        if (std::max(p.a.x, p.b.x) < std::min(q.a.x, q.b.x) || std::max(q.a.x, q.b.x) < std::min(p.a.x, p.b.x) ||
            std::max(p.a.y, p.b.y) < std::min(q.a.y, q.b.y) || std::max(q.a.y, q.b.y) < std::min(p.a.y, p.b.y))
          continue;  // boxes apart
        if (geom::segments_overlap_collinearly(p.a, p.b, q.a, q.b))
          pairs.push_back({in_cell[v].second, in_cell[u].second});  // in_cell sorted: v's id > u's
      }
    i = j;
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  // Each segment in order loses what the kept pieces of the earlier ones it overlaps cover.
  std::vector<std::vector<Seg>> kept(segs.size());
  std::vector<Seg> on_line;
  size_t next_pair = 0;
  for (uint32_t id = 0; id < segs.size(); ++id) {
    on_line.clear();
    for (; next_pair < pairs.size() && pairs[next_pair].first == id; ++next_pair)
      for (const Seg& k : kept[pairs[next_pair].second])
        if (geom::segments_overlap_collinearly(segs[id].a, segs[id].b, k.a, k.b)) on_line.push_back(k);
    if (on_line.empty()) {
      kept[id] = {segs[id]};
      continue;
    }
    kept[id] = subtract(segs[id], on_line);
    ++out.pieces;
    double kept_len = 0.0;
    for (const Seg& q : kept[id]) kept_len += distance(q.b, q.a);
    out.removed_px += std::max(0.0, distance(segs[id].b, segs[id].a) - kept_len);
  }

  // The paths again, cut where a piece was taken out.
  uint32_t id = 0;
  for (const Polyline& p : paths) {
    bool moved = false;  // any segment of positive length
    Polyline cur;
    auto flush = [&] {
      if (cur.size() >= 2) out.paths.push_back(std::move(cur));
      cur.clear();
    };
    for (size_t i = 1; i < p.size(); ++i) {
      if (p[i] == p[i - 1]) continue;
      moved = true;
      const std::vector<Seg>& left = kept[id++];
      for (const Seg& q : left) {
        if (cur.empty() || cur.back() != q.a) {
          flush();
          cur.push_back(q.a);
        }
        cur.push_back(q.b);
      }
      if (left.empty() || left.back().b != p[i]) flush();  // the path is cut here
    }
    flush();
    if (!moved && !p.empty()) out.paths.push_back(p.size() >= 2 ? p : Polyline{p[0], p[0]});
  }
  return out;
}

}  // namespace inkline::plot
