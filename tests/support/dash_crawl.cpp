#include "support/dash_crawl.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

// A path of a dashed SVG as the measure sees it: its polyline, arc lengths and pattern.
struct DashedLine {
  std::vector<glm::dvec2> points;
  std::vector<double> s;
  std::vector<double> dash;  // empty: the path is one dash
  double offset = 0.0;
};

std::vector<DashedLine> dashed_lines(const std::string& file) {
  std::vector<DashedLine> out;
  for (const SvgPath& path : svg_paths(file)) {
    if (path.hatching) continue;
    const std::vector<double> dash = svg_numbers(style_value(path.style, "stroke-dasharray"));
    const std::vector<double> offset = svg_numbers(style_value(path.style, "stroke-dashoffset"));
    for (const auto& line : path.subpaths) {
      if (line.size() < 2) continue;
      DashedLine d;
      d.points = line;
      d.s = {0.0};
      for (size_t i = 1; i < line.size(); ++i) d.s.push_back(d.s.back() + glm::length(line[i] - line[i - 1]));
      d.dash = dash;
      d.offset = offset.empty() ? 0.0 : offset[0];
      out.push_back(std::move(d));
    }
  }
  return out;
}

// f(centre, arc length, length) for every drawn dash of d. A path with a dash array holds one
// dash per "on" interval of its pattern (started stroke-dashoffset into it); a dash counts,
// at the centre of its interval, when that centre lies on the path (a dash cut by the path's
// end is counted where its pattern puts it). A path without one is itself a dash, centred at
// half its length.
template <class F>
void each_dash_of(const DashedLine& d, F f) {
  const double length = d.s.back();
  if (d.dash.empty()) {
    f(point_at(d.points, d.s, length * 0.5), length * 0.5, length);
    return;
  }
  double period = 0.0;
  for (double v : d.dash) period += v;
  if (!(period > 0.0)) return;
  const double o = d.offset;
  // Pattern position x is at arc length x − o; every period from before the start.
  for (double base = std::floor(o / period) * period - period; base - o <= length; base += period) {
    double at = base;
    for (size_t j = 0; j < d.dash.size(); at += d.dash[j], ++j) {
      if (j % 2 == 1) continue;  // the gaps
      const double c = at + d.dash[j] * 0.5 - o;
      if (c >= 0.0 && c <= length) f(point_at(d.points, d.s, c), c, d.dash[j]);
    }
  }
}

// f(centre, length) for every drawn dash of the file.
template <class F>
void each_dash(const std::string& file, F f) {
  for (const DashedLine& d : dashed_lines(file))
    each_dash_of(d, [&](glm::dvec2 p, double, double len) { f(p, len); });
}

// The distance along the pattern from pattern position x to the nearest dash centre [px].
double to_dash_centre(const std::vector<double>& dash, double x) {
  double period = 0.0;
  for (double v : dash) period += v;
  if (!(period > 0.0)) return 0.0;
  x -= std::floor(x / period) * period;
  double best = period, at = 0.0;
  for (size_t j = 0; j < dash.size(); at += dash[j], ++j) {
    if (j % 2 == 1) continue;
    const double c = at + dash[j] * 0.5;
    for (double k : {-1.0, 0.0, 1.0}) best = std::min(best, std::abs(x - (c + k * period)));
  }
  return best;
}

constexpr double kEndPx = 0.5;  // a nearest point this near a path's end is at the end [px]

// Whether each of next's centres lies farther than radius_px from every centre of before.
std::vector<bool> jumped_centres(const std::vector<glm::dvec2>& before, const std::vector<glm::dvec2>& next,
                                 double radius_px) {
  // A grid of cells radius_px wide: a centre's near ones are in its cell's 3 × 3.
  const double cell = std::max(radius_px, 1e-9);
  std::map<std::pair<long, long>, std::vector<glm::dvec2>> grid;
  auto key = [&](glm::dvec2 p) { return std::make_pair(long(std::floor(p.x / cell)), long(std::floor(p.y / cell))); };
  for (glm::dvec2 p : before) grid[key(p)].push_back(p);
  std::vector<bool> out;
  out.reserve(next.size());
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
    out.push_back(!near);
  }
  return out;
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

std::vector<double> dash_spacings(const std::string& svg_file) {
  std::vector<double> out;
  for (const DashedLine& d : dashed_lines(svg_file)) {
    if (d.dash.empty()) continue;
    std::vector<double> at;
    each_dash_of(d, [&](glm::dvec2, double c, double) { at.push_back(c); });
    for (size_t i = 1; i < at.size(); ++i) out.push_back(at[i] - at[i - 1]);
  }
  return out;
}

JumpCauses jump_causes(const std::string& before_svg, const std::string& next_svg, double radius_px) {
  JumpCauses out;
  const std::vector<glm::dvec2> before = dash_centres(before_svg);
  const std::vector<DashedLine> lines = dashed_lines(before_svg);
  struct Centre {
    glm::dvec2 p;
    double c;  // arc length along its line
    const DashedLine* line;
  };
  const std::vector<DashedLine> next_lines = dashed_lines(next_svg);
  std::vector<Centre> centres;
  std::vector<glm::dvec2> points;
  for (const DashedLine& d : next_lines)
    each_dash_of(d, [&](glm::dvec2 p, double c, double) { centres.push_back({p, c, &d}), points.push_back(p); });
  const std::vector<bool> jumped = jumped_centres(before, points, radius_px);
  out.dashes = centres.size();
  for (size_t i = 0; i < centres.size(); ++i) {
    if (!jumped[i]) continue;
    ++out.jumped;
    const auto& [p, c, d_line] = centres[i];
    const DashedLine& d = *d_line;
    double period = 0.0;
    for (double v : d.dash) period += v;
    const double length = d.s.back();
    // The nearest point of frame k's lines, and where it lies in its pattern.
    double best = std::numeric_limits<double>::infinity(), best_s = 0.0;
    const DashedLine* near = nullptr;
    for (const DashedLine& a : lines)
      for (size_t j = 1; j < a.points.size(); ++j) {
        const glm::dvec2 u = a.points[j] - a.points[j - 1];
        const double l2 = glm::dot(u, u);
        const double t = l2 > 0.0 ? std::clamp(glm::dot(p - a.points[j - 1], u) / l2, 0.0, 1.0) : 0.0;
        const double dist = glm::length(p - (a.points[j - 1] + t * u));
        if (dist < best) best = dist, best_s = a.s[j - 1] + t * (a.s[j] - a.s[j - 1]), near = &a;
      }
    if (!near || best > radius_px) {
      ++out.line_moved;
      ++out.no_line;
    } else if (!near->dash.empty() && to_dash_centre(near->dash, best_s + near->offset) <= radius_px) {
      // In phase here: the centre was off the path's end, or the line's own move added to
      // the centre's along it took it past radius_px.
      const bool at_end = best_s < kEndPx || best_s > near->s.back() - kEndPx;
      ++(at_end ? out.end_crossed : out.line_moved);
    } else if (std::min(c, length - c) < (period > 0.0 ? period : 16.0) / 4.0) {
      ++out.pattern_at_end;
    } else {
      ++out.pattern_inside;
    }
  }
  return out;
}

double jumped_share(const std::vector<glm::dvec2>& before, const std::vector<glm::dvec2>& next,
                    double radius_px) {
  if (next.empty()) return 0.0;
  const std::vector<bool> jumped = jumped_centres(before, next, radius_px);
  return double(std::count(jumped.begin(), jumped.end(), true)) / double(next.size());
}

}  // namespace inkline::test
