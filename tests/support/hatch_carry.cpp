#include "support/hatch_carry.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "support/svg_paths.h"

namespace inkline::test {

std::vector<StrokeEnds> hatch_stroke_ends(const std::string& svg_file) {
  std::vector<StrokeEnds> out;
  for (const SvgPath& path : svg_paths(svg_file)) {
    if (!path.hatching) continue;
    for (const auto& line : path.subpaths)
      if (!line.empty()) out.emplace_back(line.front(), line.back());
  }
  return out;
}

double carried_share(const std::vector<StrokeEnds>& before, const std::vector<StrokeEnds>& next,
                     double radius_px) {
  if (next.empty()) return 0.0;
  // A grid of cells radius_px wide over both end points of the strokes before: a stroke's
  // candidates are those with an end in the 3 × 3 cells around its first end.
  const double cell = std::max(radius_px, 1e-9);
  auto key = [&](glm::dvec2 p) { return std::make_pair(long(std::floor(p.x / cell)), long(std::floor(p.y / cell))); };
  std::map<std::pair<long, long>, std::vector<size_t>> grid;
  for (size_t i = 0; i < before.size(); ++i) {
    grid[key(before[i].first)].push_back(i);
    if (key(before[i].second) != key(before[i].first)) grid[key(before[i].second)].push_back(i);
  }
  auto near = [&](glm::dvec2 p, glm::dvec2 q) { return glm::length(p - q) <= radius_px; };
  size_t carried = 0;
  for (const StrokeEnds& s : next) {
    const auto [cx, cy] = key(s.first);
    bool found = false;
    for (long dx = -1; dx <= 1 && !found; ++dx)
      for (long dy = -1; dy <= 1 && !found; ++dy) {
        auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end()) continue;
        for (size_t i : it->second) {
          const StrokeEnds& b = before[i];
          if ((near(s.first, b.first) && near(s.second, b.second)) ||
              (near(s.first, b.second) && near(s.second, b.first))) {
            found = true;
            break;
          }
        }
      }
    carried += found;
  }
  return double(carried) / double(next.size());
}

}  // namespace inkline::test
