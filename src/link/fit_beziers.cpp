#include "link/fit_beziers.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "core/tolerances.h"

namespace inkline {
namespace {

using glm::dvec2;
using tol::kFitMinHandleFraction;
using tol::kFitMinSamples;
using tol::kFitReparamRounds;
using tol::kFitSampleStepPx;

dvec2 bez(const dvec2* c, double t) { return cubic_point(c[0], c[1], c[2], c[3], t); }
dvec2 bez1(const dvec2* c, double t) {  // first derivative
  const double s = 1.0 - t;
  return (c[1] - c[0]) * (3 * s * s) + (c[2] - c[1]) * (6 * s * t) + (c[3] - c[2]) * (3 * t * t);
}
dvec2 bez2(const dvec2* c, double t) {  // second derivative
  return (c[2] - c[1] * 2.0 + c[0]) * (6 * (1.0 - t)) + (c[3] - c[2] * 2.0 + c[1]) * (6 * t);
}

dvec2 unit(dvec2 v) {
  const double l = glm::length(v);
  return l > 0.0 ? v / l : dvec2(0.0);
}

class Fitter {
 public:
  Fitter(const std::vector<dvec2>& pts, double err) : p_(pts), err_(err) {}

  // Fits p_[first..last] with unit end tangents t1 (leaving first) and t2 (entering last,
  // pointing backwards), appending c1 c2 p_last to out (p_first is already there).
  void fit(size_t first, size_t last, dvec2 t1, dvec2 t2, std::vector<dvec2>& out) {
    if (last - first == 1) {  // a straight piece, exactly
      const dvec2 a = p_[first], b = p_[last];
      out.push_back(a + (b - a) / 3.0);
      out.push_back(a + (b - a) * (2.0 / 3.0));
      out.push_back(b);
      return;
    }
    std::vector<double> u = chord_params(first, last);
    dvec2 c[4];
    size_t split = (first + last) / 2;
    for (int round = 0; round <= kFitReparamRounds; ++round) {
      generate(first, last, u, t1, t2, c);
      double max_err = 0.0;
      split = max_error(first, last, u, c, max_err);
      if (max_err <= err_ && curve_near_polyline(first, last, c)) {
        out.push_back(c[1]);
        out.push_back(c[2]);
        out.push_back(c[3]);
        return;
      }
      if (max_err > 4.0 * err_) break;  // too far: reparameterising will not save it
      reparameterize(first, last, u, c);
    }
    split = std::clamp(split, first + 1, last - 1);
    const dvec2 tc = unit(p_[split - 1] - p_[split + 1]);
    fit(first, split, t1, tc, out);
    fit(split, last, -tc, t2, out);
  }

 private:
  std::vector<double> chord_params(size_t first, size_t last) const {
    std::vector<double> u(last - first + 1, 0.0);
    for (size_t i = first + 1; i <= last; ++i)
      u[i - first] = u[i - first - 1] + glm::length(p_[i] - p_[i - 1]);
    for (double& x : u) x /= u.back();
    return u;
  }

  // Least-squares control points with fixed end tangents (Schneider's GenerateBezier).
  void generate(size_t first, size_t last, const std::vector<double>& u, dvec2 t1, dvec2 t2,
                dvec2* c) const {
    const dvec2 p0 = p_[first], p3 = p_[last];
    double C[2][2] = {{0, 0}, {0, 0}}, X[2] = {0, 0};
    for (size_t i = first; i <= last; ++i) {
      const double t = u[i - first], s = 1.0 - t;
      const double b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
      const dvec2 a1 = t1 * b1, a2 = t2 * b2;
      C[0][0] += glm::dot(a1, a1);
      C[0][1] += glm::dot(a1, a2);
      C[1][1] += glm::dot(a2, a2);
      const dvec2 tmp = p_[i] - (p0 * (b0 + b1) + p3 * (b2 + b3));
      X[0] += glm::dot(a1, tmp);
      X[1] += glm::dot(a2, tmp);
    }
    C[1][0] = C[0][1];
    const double det = C[0][0] * C[1][1] - C[0][1] * C[1][0];
    double alpha1 = 0.0, alpha2 = 0.0;
    if (det != 0.0) {
      alpha1 = (X[0] * C[1][1] - X[1] * C[0][1]) / det;
      alpha2 = (C[0][0] * X[1] - C[1][0] * X[0]) / det;
    }
    const double chord = glm::length(p3 - p0);
    if (!(alpha1 > kFitMinHandleFraction * chord) || !(alpha2 > kFitMinHandleFraction * chord)) alpha1 = alpha2 = chord / 3.0;
    c[0] = p0;
    c[1] = p0 + t1 * alpha1;
    c[2] = p3 + t2 * alpha2;
    c[3] = p3;
  }

  // Largest distance of a polyline vertex from the curve at its parameter; returns its index.
  size_t max_error(size_t first, size_t last, const std::vector<double>& u, const dvec2* c,
                   double& max_err) const {
    size_t at = (first + last) / 2;
    max_err = 0.0;
    for (size_t i = first + 1; i < last; ++i) {
      const double d = glm::length(bez(c, u[i - first]) - p_[i]);
      if (d > max_err) max_err = d, at = i;
    }
    return at;
  }

  // Samples of the curve all lie within err_ of the polyline piece first..last.
  bool curve_near_polyline(size_t first, size_t last, const dvec2* c) const {
    const double chord = glm::length(c[1] - c[0]) + glm::length(c[2] - c[1]) + glm::length(c[3] - c[2]);
    const int n = std::max(kFitMinSamples, int(std::ceil(chord / kFitSampleStepPx)));
    for (int k = 1; k < n; ++k) {
      const dvec2 q = bez(c, double(k) / n);
      double best = INFINITY;
      for (size_t i = first; i < last && best > err_; ++i)
        best = std::min(best, distance_to_segment(q, p_[i], p_[i + 1]));
      if (best > err_) return false;
    }
    return true;
  }

  // One Newton step per vertex towards its closest curve point.
  void reparameterize(size_t first, size_t last, std::vector<double>& u, const dvec2* c) const {
    for (size_t i = first; i <= last; ++i) {
      double& t = u[i - first];
      const dvec2 d = bez(c, t) - p_[i], d1 = bez1(c, t), d2 = bez2(c, t);
      const double den = glm::dot(d1, d1) + glm::dot(d, d2);
      if (den != 0.0) t = std::clamp(t - glm::dot(d, d1) / den, 0.0, 1.0);
    }
  }

  const std::vector<dvec2>& p_;
  double err_;
};

}  // namespace

std::vector<dvec2> fit_beziers(const std::vector<dvec2>& polyline, bool closed, const FitOptions& opt) {
  std::vector<dvec2> pts;
  for (dvec2 p : polyline)
    if (pts.empty() || p != pts.back()) pts.push_back(p);
  if (closed && pts.size() > 1 && pts.back() == pts.front()) pts.pop_back();
  if (pts.size() < 2) return pts;
  if (closed && pts.size() < 3) closed = false;

  // Corners: vertices turning by more than corner_deg.
  const size_t n = pts.size();
  const double cos_corner = std::cos(radians(opt.corner_deg));
  auto is_corner = [&](size_t i) {
    const dvec2 a = pts[(i + n - 1) % n], b = pts[i], c = pts[(i + 1) % n];
    return glm::dot(unit(b - a), unit(c - b)) < cos_corner;
  };
  if (closed) {
    // Start at a corner when there is one, so the seam is a corner or smooth.
    size_t start = 0;
    for (size_t i = 0; i < n; ++i)
      if (is_corner(i)) { start = i; break; }
    std::rotate(pts.begin(), pts.begin() + long(start), pts.end());
    pts.push_back(pts.front());
  }
  const size_t m = pts.size();
  std::vector<size_t> cuts = {0};
  for (size_t i = 1; i + 1 < m; ++i) {
    const dvec2 a = pts[i - 1], b = pts[i], c = pts[i + 1];
    if (glm::dot(unit(b - a), unit(c - b)) < cos_corner) cuts.push_back(i);
  }
  cuts.push_back(m - 1);

  // A smooth seam of a closed path gets the tangent through its start.
  const bool smooth_seam = closed && !is_corner(0);
  const dvec2 seam = unit(pts[1] - pts[m - 2]);

  Fitter fitter(pts, opt.max_error_px);
  std::vector<dvec2> out = {pts[0]};
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const size_t a = cuts[k], b = cuts[k + 1];
    dvec2 t1 = unit(pts[a + 1] - pts[a]), t2 = unit(pts[b - 1] - pts[b]);
    if (smooth_seam && a == 0) t1 = seam;
    if (smooth_seam && b == m - 1) t2 = -seam;
    fitter.fit(a, b, t1, t2, out);
  }
  return out;
}

}  // namespace inkline
