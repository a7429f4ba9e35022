#include "support/dash_crawl.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <pugixml.hpp>

#include "export/svg_diff.h"

namespace inkline::test {
namespace {

// The SVG without its hatching groups, as text for the reader of inkline diff.
std::string without_hatching(const std::string& file) {
  pugi::xml_document doc;
  if (!doc.load_file(file.c_str())) return {};
  std::vector<pugi::xml_node> drop;
  for (pugi::xpath_node n : doc.select_nodes("//*[local-name()='g'][contains(@id, 'hatching')]"))
    drop.push_back(n.node());
  for (pugi::xml_node n : drop) n.parent().remove_child(n);
  struct Writer : pugi::xml_writer {
    std::string s;
    void write(const void* data, size_t size) override { s.append(static_cast<const char*>(data), size); }
  } w;
  doc.save(w);
  return w.s;
}

template <class F>
void each_dash(const std::string& file, F f) {
  const SvgGeometry g = parse_svg_geometry(without_hatching(file), file);
  for (const auto& line : g.polylines) {
    std::vector<double> s{0.0};
    for (size_t i = 1; i < line.size(); ++i) s.push_back(s.back() + glm::length(line[i] - line[i - 1]));
    if (line.empty()) continue;
    const double half = s.back() * 0.5;
    size_t i = 1;
    while (i + 1 < line.size() && s[i] < half) ++i;
    glm::dvec2 c = line[0];
    if (line.size() > 1) {
      const double len = s[i] - s[i - 1];
      const double t = len > 0.0 ? (half - s[i - 1]) / len : 0.0;
      c = line[i - 1] + (line[i] - line[i - 1]) * t;
    }
    f(c, s.back());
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
