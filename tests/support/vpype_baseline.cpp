#include "support/vpype_baseline.h"

#include <algorithm>
#include <limits>
#include <tuple>

#include "geom/predicates.h"
#include "support/svg_paths.h"

namespace inkline::test {
namespace {

double dist(glm::dvec2 a, glm::dvec2 b) { return glm::length(a - b); }

// vpype's LineIndex.find_nearest_within: the line (index, whether reversed) with an end
// nearest p within tol, or -1.
std::pair<long, bool> nearest_within(const std::vector<Line>& lines, const std::vector<bool>& used,
                                     glm::dvec2 p, double tol) {
  long best = -1;
  bool rev = false;
  double best_d = tol;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (used[i]) continue;
    const double d0 = dist(lines[i].front(), p), d1 = dist(lines[i].back(), p);
    if (d0 <= best_d && (best < 0 || d0 < best_d)) best_d = d0, best = long(i), rev = false;
    if (d1 <= best_d && (best < 0 || d1 < best_d)) best_d = d1, best = long(i), rev = true;
  }
  return {best, rev};
}

}  // namespace

std::vector<Line> vpype_linemerge(std::vector<Line> lines, double tol_px) {
  std::vector<Line> out;
  std::vector<bool> used(lines.size(), false);
  for (size_t i = 0; i < lines.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    Line line = lines[i];
    while (true) {
      auto [idx, rev] = nearest_within(lines, used, line.back(), tol_px);
      if (idx < 0) {
        std::tie(idx, rev) = nearest_within(lines, used, line.front(), tol_px);
        if (idx >= 0) std::reverse(line.begin(), line.end());
      }
      if (idx < 0) break;
      used[size_t(idx)] = true;
      Line next = lines[size_t(idx)];
      if (rev) std::reverse(next.begin(), next.end());
      line.insert(line.end(), next.begin(), next.end());
    }
    out.push_back(std::move(line));
  }
  return out;
}

std::vector<Line> vpype_linesort(std::vector<Line> lines, glm::dvec2 home) {
  std::vector<Line> out;
  std::vector<bool> used(lines.size(), false);
  glm::dvec2 pen = home;
  for (size_t k = 0; k < lines.size(); ++k) {
    auto [idx, rev] = nearest_within(lines, used, pen, std::numeric_limits<double>::infinity());
    used[size_t(idx)] = true;
    Line next = std::move(lines[size_t(idx)]);
    if (rev) std::reverse(next.begin(), next.end());
    pen = next.back();
    out.push_back(std::move(next));
  }
  return out;
}

double pen_up_travel(const std::vector<Line>& lines, glm::dvec2 home) {
  double t = 0.0;
  glm::dvec2 pen = home;
  for (const Line& l : lines) {
    if (l.empty()) continue;
    t += dist(pen, l.front());
    pen = l.back();
  }
  return t;
}

std::vector<std::vector<Line>> svg_pen_layers(const std::string& svg_file) {
  std::vector<std::string> pens;
  std::vector<std::vector<Line>> layers;
  for (const SvgPath& p : svg_paths(svg_file)) {
    const std::string pen = style_value(p.style, "stroke") + "/" + style_value(p.style, "stroke-width");
    auto it = std::find(pens.begin(), pens.end(), pen);
    if (it == pens.end()) pens.push_back(pen), layers.emplace_back(), it = pens.end() - 1;
    for (const auto& sp : p.subpaths)
      if (!sp.empty()) layers[size_t(it - pens.begin())].push_back(sp);
  }
  return layers;
}

size_t collinear_overlaps(const std::vector<std::vector<Line>>& layers) {
  struct S {
    glm::dvec2 a, b;
    double x0, x1;
  };
  std::vector<S> segs;
  for (const auto& layer : layers)
    for (const Line& l : layer)
      for (size_t i = 1; i < l.size(); ++i)
        if (l[i] != l[i - 1])
          segs.push_back({l[i - 1], l[i], std::min(l[i].x, l[i - 1].x), std::max(l[i].x, l[i - 1].x)});
  std::sort(segs.begin(), segs.end(), [](const S& a, const S& b) { return a.x0 < b.x0; });
  size_t n = 0;
  for (size_t i = 0; i < segs.size(); ++i)
    for (size_t j = i + 1; j < segs.size() && segs[j].x0 <= segs[i].x1; ++j)
      if (geom::segments_overlap_collinearly(segs[i].a, segs[i].b, segs[j].a, segs[j].b)) ++n;
  return n;
}

}  // namespace inkline::test
