#include "plot/join_paths.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "plot/segment_grid.h"

namespace inkline::plot {
namespace {

struct Pair {
  double d;
  uint32_t e, f;  // end indices, e < f
};

bool is_closed(const Polyline& p) { return p.size() > 2 && p.front() == p.back(); }

glm::dvec2 end_point(const std::vector<Polyline>& paths, uint32_t e) {
  const Polyline& p = paths[e / 2];
  return e % 2 == 0 ? p.front() : p.back();
}

uint32_t find(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

Joined join_paths(const std::vector<Polyline>& paths, double tol_px) {
  Joined out;
  const size_t n = paths.size();
  std::vector<uint32_t> ends;  // the ends that may join
  glm::dvec2 lo(INFINITY), hi(-INFINITY);
  for (size_t i = 0; i < n; ++i) {
    if (paths[i].empty() || is_closed(paths[i])) continue;
    for (uint32_t k = 0; k < 2; ++k) {
      ends.push_back(uint32_t(2 * i + k));
      const glm::dvec2 p = end_point(paths, ends.back());
      lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
  }
  std::vector<Pair> pairs;
  if (!ends.empty() && tol_px >= 0.0) {
    const GridFrame grid = GridFrame::over(lo, hi, std::max(tol_px, 1e-9));
    std::unordered_map<int64_t, std::vector<uint32_t>> cells;
    for (uint32_t e : ends) cells[grid.key(grid.cell_of(end_point(paths, e)))].push_back(e);
    for (uint32_t e : ends) {
      const glm::dvec2 p = end_point(paths, e);
      const glm::ivec2 c = grid.cell_of(p);
      for (int y = std::max(c.y - 1, 0); y <= std::min(c.y + 1, grid.side_y - 1); ++y)
        for (int x = std::max(c.x - 1, 0); x <= std::min(c.x + 1, grid.side_x - 1); ++x) {
          auto it = cells.find(grid.key({x, y}));
          if (it == cells.end()) continue;
          for (uint32_t f : it->second) {
            if (f <= e || f / 2 == e / 2) continue;
            const double d = distance(end_point(paths, f), p);
            if (d <= tol_px) pairs.push_back({d, e, f});
          }
        }
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d != b.d ? a.d < b.d : a.e != b.e ? a.e < b.e : a.f < b.f;
  });
  constexpr uint32_t kFree = 0xffffffffu;
  std::vector<uint32_t> partner(2 * n, kFree);
  std::vector<uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const Pair& q : pairs) {
    if (partner[q.e] != kFree || partner[q.f] != kFree) continue;
    const uint32_t a = find(parent, q.e / 2), b = find(parent, q.f / 2);
    if (a == b) continue;
    parent[a] = b;
    partner[q.e] = q.f, partner[q.f] = q.e;
    ++out.joins;
  }

  std::vector<bool> done(n, false);
  for (size_t i = 0; i < n; ++i) {
    if (done[i]) continue;
    const bool free0 = partner[2 * i] == kFree, free1 = partner[2 * i + 1] == kFree;
    if (!free0 && !free1) continue;  // inside a chain: drawn from the chain's first path
    // Walk from the free end: enter each path at end `in`, leave at the other.
    Polyline line;
    uint32_t in = uint32_t(2 * i + (free0 ? 0 : 1));
    while (true) {
      const uint32_t p = in / 2;
      done[p] = true;
      const Polyline& src = paths[p];
      const size_t start = !line.empty() && line.back() == (in % 2 == 0 ? src.front() : src.back()) ? 1 : 0;
      if (in % 2 == 0) line.insert(line.end(), src.begin() + ptrdiff_t(start), src.end());
      else line.insert(line.end(), src.rbegin() + ptrdiff_t(start), src.rend());
      const uint32_t out_end = in ^ 1u;
      if (partner[out_end] == kFree) break;
      in = partner[out_end];
    }
    out.paths.push_back(std::move(line));
  }
  return out;
}

}  // namespace inkline::plot
