#include "stylize/stroke_ops.h"

#include <algorithm>
#include <cmath>

#include "core/tolerances.h"

namespace inkline {
namespace {

glm::dvec2 normal_of(glm::dvec2 d) { return {-d.y, d.x}; }

glm::dvec2 unit_dir(glm::dvec2 a, glm::dvec2 b) { return glm::normalize(b - a); }

// Incoming and outgoing unit directions at vertex i (end vertices of an open line reuse
// their one segment's direction).
void directions_at(const std::vector<glm::dvec2>& p, size_t i, bool closed, glm::dvec2& d_in,
                   glm::dvec2& d_out) {
  const size_t n = p.size();
  if (closed) {
    d_in = unit_dir(p[(i + n - 1) % n], p[i]);
    d_out = unit_dir(p[i], p[(i + 1) % n]);
    return;
  }
  d_out = i + 1 < n ? unit_dir(p[i], p[i + 1]) : unit_dir(p[i - 1], p[i]);
  d_in = i > 0 ? unit_dir(p[i - 1], p[i]) : d_out;
}

}  // namespace

StrokeLine drop_repeated_points(const StrokeLine& in, bool closed) {
  StrokeLine out;
  for (size_t i = 0; i < in.points.size(); ++i) {
    if (!out.points.empty() && glm::length(in.points[i] - out.points.back()) < tol::kSamePointPx)
      continue;  // zero-length segment: dropped
    out.points.push_back(in.points[i]);
    out.depth.push_back(i < in.depth.size() ? in.depth[i] : 0.0);
  }
  if (closed && out.points.size() > 1 &&
      glm::length(out.points.back() - out.points.front()) < tol::kSamePointPx) {
    out.points.pop_back();
    out.depth.pop_back();
  }
  return out;
}

StrokeLine resample(const StrokeLine& in, double max_spacing_px) {
  if (max_spacing_px <= 0.0 || in.points.size() < 2) return in;
  StrokeLine out;
  out.points.push_back(in.points[0]);
  out.depth.push_back(in.depth[0]);
  for (size_t i = 1; i < in.points.size(); ++i) {
    const glm::dvec2 a = in.points[i - 1], b = in.points[i];
    const double za = in.depth[i - 1], zb = in.depth[i];
    const int parts = std::max(1, int(std::ceil(glm::length(b - a) / max_spacing_px)));
    for (int k = 1; k < parts; ++k) {
      const double t = double(k) / parts;
      out.points.push_back(a + (b - a) * t);
      out.depth.push_back(za + (zb - za) * t);
    }
    out.points.push_back(b);
    out.depth.push_back(zb);
  }
  return out;
}

glm::dvec2 rib_direction(glm::dvec2 d_in, glm::dvec2 d_out) {
  const glm::dvec2 sum = normal_of(d_in) + normal_of(d_out);
  const double len = glm::length(sum);
  if (len == 0.0) return d_in;  // exact 180-degree turn: normals cancel
  return sum / len;
}

double miter_scale(glm::dvec2 d_in, glm::dvec2 d_out, double miter_limit) {
  const glm::dvec2 r = rib_direction(d_in, d_out);
  const double rn = std::abs(glm::dot(r, normal_of(d_out)));
  // f = |r| / |r . n| with |r| = 1; f > miter_limit (and rn = 0) is capped.
  if (rn * miter_limit <= 1.0) return miter_limit;
  return 1.0 / rn;
}

std::vector<glm::dvec2> ribs(const std::vector<glm::dvec2>& points,
                             const std::vector<double>& half_width, bool closed,
                             double miter_limit) {
  std::vector<glm::dvec2> r(points.size(), glm::dvec2(0.0));
  if (points.size() < 2) return r;
  for (size_t i = 0; i < points.size(); ++i) {
    glm::dvec2 d_in, d_out;
    directions_at(points, i, closed, d_in, d_out);
    r[i] = rib_direction(d_in, d_out) * (half_width[i] * miter_scale(d_in, d_out, miter_limit));
  }
  return r;
}

std::vector<glm::dvec2> vertex_normals(const std::vector<glm::dvec2>& points, bool closed) {
  std::vector<glm::dvec2> n(points.size(), glm::dvec2(0.0));
  if (points.size() < 2) return n;
  for (size_t i = 0; i < points.size(); ++i) {
    glm::dvec2 d_in, d_out;
    directions_at(points, i, closed, d_in, d_out);
    n[i] = rib_direction(d_in, d_out);
  }
  return n;
}

double flare_factor(FlareMode mode, size_t i, size_t n) {
  if (mode == FlareMode::None || n < 2) return 1.0;
  double t = double(i) / double(n - 1);
  if (mode == FlareMode::Symmetric) t = 2.0 * t - 1.0;
  return std::sqrt(std::max(0.0, 1.0 - t * t));
}

double taper_inside_factor(double s, double length) {
  if (length <= 0.0 || s >= length) return 1.0;
  const double u = 1.0 - std::max(0.0, s) / length;
  return std::sqrt(std::max(0.0, 1.0 - u * u));
}

double taper_extend_factor(double s, double length) {
  if (length <= 0.0) return 0.0;
  const double u = std::clamp(s / length, 0.0, 1.0);
  return std::sqrt(std::max(0.0, 1.0 - u * u));
}

double depth_cue_factor(double S, double z, double z_min, double z_max) {
  const double range = z_max - z_min;
  if (!(range >= tol::kFlatDepthRangeNdc)) return 1.0;  // also NaN-safe
  return std::max(0.0, 1.0 + S * (z_max + z_min - 2.0 * z) / range);
}

double distance_cue_factor(double px_per_unit_now, double px_per_unit_initial) {
  if (!(px_per_unit_now > 0.0) || !(px_per_unit_initial > 0.0)) return 1.0;
  return std::sqrt(px_per_unit_now / px_per_unit_initial);
}

}  // namespace inkline
