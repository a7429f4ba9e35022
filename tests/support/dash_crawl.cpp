#include "support/dash_crawl.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "support/svg_paths.h"

namespace inkline::test {
namespace {

glm::dvec2 point_at(const std::vector<glm::dvec2>& line, const std::vector<double>& s, double at) {
  size_t i = 1;
  while (i + 1 < line.size() && s[i] < at) ++i;
  const double len = s[i] - s[i - 1];
  const double t = len > 0.0 ? std::clamp((at - s[i - 1]) / len, 0.0, 1.0) : 0.0;
  return line[i - 1] + (line[i] - line[i - 1]) * t;
}

// f(centre, length) for every drawn dash. A path with a dash array holds one dash per "on"
// interval of its pattern (started stroke-dashoffset into it); a dash counts, at the centre
// of its interval, when that centre lies on the path (a dash cut by the path's end is
// counted where its pattern puts it). A path without one is itself a dash, centred at half
// its length.
template <class F>
void each_dash(const std::string& file, F f) {
  for (const SvgPath& path : svg_paths(file)) {
    if (path.hatching) continue;
    const std::vector<double> dash = svg_numbers(style_value(path.style, "stroke-dasharray"));
    const std::vector<double> offset = svg_numbers(style_value(path.style, "stroke-dashoffset"));
    for (const auto& line : path.subpaths) {
      if (line.size() < 2) continue;
      std::vector<double> s{0.0};
      for (size_t i = 1; i < line.size(); ++i) s.push_back(s.back() + glm::length(line[i] - line[i - 1]));
      const double length = s.back();
      if (dash.empty()) {
        f(point_at(line, s, length * 0.5), length);
        continue;
      }
      double period = 0.0;
      for (double v : dash) period += v;
      if (!(period > 0.0)) continue;
      const double o = offset.empty() ? 0.0 : offset[0];
      // Pattern position x is at arc length x − o; every period from before the start.
      for (double base = std::floor(o / period) * period - period; base - o <= length; base += period) {
        double at = base;
        for (size_t j = 0; j < dash.size(); at += dash[j], ++j) {
          if (j % 2 == 1) continue;  // the gaps
          const double c = at + dash[j] * 0.5 - o;
          if (c >= 0.0 && c <= length) f(point_at(line, s, c), dash[j]);
        }
      }
    }
  }
}

}  // namespace

std::vector<glm::dvec2> dash_centres(const std::string& svg_file) {
  std::vector<glm::dvec2> out;
  each_dash(svg_file, [&](glm::dvec2 c, double) { out.push_back(c); });
  return out;
}

std::vector<double> dash_lengths(const std::string& svg_file) {
  std::vector<double> out;
  each_dash(svg_file, [&](glm::dvec2, double len) { out.push_back(len); });
  return out;
}

double jumped_share(const std::vector<glm::dvec2>& before, const std::vector<glm::dvec2>& next,
                    double radius_px) {
  if (next.empty()) return 0.0;
  // A grid of cells radius_px wide: a centre's near ones are in its cell's 3 × 3.
  const double cell = std::max(radius_px, 1e-9);
  std::map<std::pair<long, long>, std::vector<glm::dvec2>> grid;
  auto key = [&](glm::dvec2 p) { return std::make_pair(long(std::floor(p.x / cell)), long(std::floor(p.y / cell))); };
  for (glm::dvec2 p : before) grid[key(p)].push_back(p);
  size_t jumped = 0;
  for (glm::dvec2 p : next) {
    const auto [cx, cy] = key(p);
    bool near = false;
    for (long dx = -1; dx <= 1 && !near; ++dx)
      for (long dy = -1; dy <= 1 && !near; ++dy) {
        auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end()) continue;
        for (glm::dvec2 q : it->second)
          if (glm::length(p - q) <= radius_px) { near = true; break; }
      }
    jumped += !near;
  }
  return double(jumped) / double(next.size());
}

}  // namespace inkline::test
