#include "plot/collect_pens.h"

#include <algorithm>
#include <cmath>

#include "core/tolerances.h"

namespace inkline::plot {
namespace {

double chord_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 d = b - a;
  const double len2 = glm::dot(d, d);
  if (len2 == 0.0) return glm::length(p - a);
  const double t = std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0);
  return glm::length(p - (a + t * d));
}

void flatten_piece(glm::dvec2 p0, glm::dvec2 c0, glm::dvec2 c1, glm::dvec2 p1, double tol, int depth,
                   Polyline& out) {
  const bool flat = chord_distance(c0, p0, p1) <= tol && chord_distance(c1, p0, p1) <= tol;
  if (flat || depth >= tol::kPlotMaxFlattenDepth || !std::isfinite(c0.x + c0.y + c1.x + c1.y)) {
    out.push_back(p1);
    return;
  }
  const glm::dvec2 a = (p0 + c0) * 0.5, b = (c0 + c1) * 0.5, c = (c1 + p1) * 0.5;
  const glm::dvec2 ab = (a + b) * 0.5, bc = (b + c) * 0.5, m = (ab + bc) * 0.5;
  flatten_piece(p0, a, ab, m, tol, depth + 1, out);
  flatten_piece(m, bc, c, p1, tol, depth + 1, out);
}

Pen pen_of(const Stroke& s) {
  Pen p;
  p.color = s.color;
  p.color.a = 1.0;
  p.width = s.width;
  return p;
}

PenPaths& pen_paths(CollectedPens& out, const Pen& pen, LayerKind kind) {
  for (PenPaths& pp : out.pens)
    if (same_pen(pp.pen, pen)) return pp;
  out.pens.push_back({pen, kind, {}});
  return out.pens.back();
}

}  // namespace

double polyline_length(const Polyline& p) {
  double s = 0.0;
  for (size_t i = 1; i < p.size(); ++i) s += distance(p[i], p[i - 1]);
  return s;
}

Polyline flatten_cubic(const std::vector<glm::dvec2>& points, double tol_px) {
  Polyline out;
  if (points.empty()) return out;
  out.push_back(points[0]);
  for (size_t i = 1; i + 2 < points.size(); i += 3)
    flatten_piece(points[i - 1], points[i], points[i + 1], points[i + 2], tol_px, 0, out);
  return out;
}

std::vector<Polyline> cut_dashes(const Polyline& line, const std::vector<double>& dash_in, double offset) {
  std::vector<double> dash = dash_in;
  if (dash.size() % 2 == 1) dash.insert(dash.end(), dash_in.begin(), dash_in.end());
  double period = 0.0;
  for (double d : dash) period += d;
  if (dash.empty() || !(period > 0.0) || !std::isfinite(period)) return {line};
  // Where in the pattern the first point lies: entry k, `left` of it still to go.
  double phase = std::fmod(offset, period);
  if (phase < 0.0) phase += period;
  size_t k = 0;
  while (phase >= dash[k]) phase -= dash[k], k = (k + 1) % dash.size();
  double left = dash[k] - phase;
  std::vector<Polyline> out;
  Polyline cur;
  if (k % 2 == 0) cur.push_back(line[0]);
  for (size_t i = 1; i < line.size(); ++i) {
    glm::dvec2 a = line[i - 1];
    const glm::dvec2 b = line[i];
    double seg = distance(a, b);
    while (seg > left) {  // the pattern changes inside this segment
      const glm::dvec2 p = a + (b - a) * (left / seg);
      if (k % 2 == 0) {
        cur.push_back(p);
        if (cur.size() >= 2 && polyline_length(cur) > 0.0) out.push_back(std::move(cur));
        cur.clear();
      } else {
        cur = {p};
      }
      seg -= left;
      a = p;
      k = (k + 1) % dash.size();
      left = dash[k];
    }
    left -= seg;
    if (k % 2 == 0) cur.push_back(b);
  }
  if (k % 2 == 0 && cur.size() >= 2 && polyline_length(cur) > 0.0) out.push_back(std::move(cur));
  return out;
}

CollectedPens collect_pens(const Frame& frame) {
  CollectedPens out;
  for (const Layer& layer : frame.layers) {
    for (const Stroke& s : layer.strokes) {
      if (s.points.size() < 2) continue;
      ++out.strokes;
      Polyline line = s.cubic ? flatten_cubic(s.points, tol::kPlotFlattenPx) : s.points;
      if (s.closed || s.paint == Paint::Fill) line.push_back(line.front());
      PenPaths& pp = pen_paths(out, pen_of(s), layer.kind);
      if (s.paint == Paint::Fill) ++out.fills_outlined;
      if (s.paint == Paint::Stroke && !s.dash.empty()) {
        std::vector<Polyline> dashes = cut_dashes(line, s.dash, s.dash_offset);
        out.dashes += dashes.size();
        for (Polyline& d : dashes) pp.paths.push_back(std::move(d));
      } else {
        pp.paths.push_back(std::move(line));
      }
    }
  }
  return out;
}

}  // namespace inkline::plot
