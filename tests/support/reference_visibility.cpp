#include "support/reference_visibility.h"

#include <algorithm>
#include <cmath>

namespace inkline::test {
namespace {

constexpr double kCellPx = 8.0;        // side of the grid cells holding the faces' image boxes
constexpr double kMinRayT = 1e-10;     // hits nearer the sample than this share of the ray are its own
constexpr double kBaryInclusive = 1e-12;  // barycentrics this far outside still hit (no cracks)

// Ray o + t d (t in (t_min, t_max)) against triangle (a, b, c).
bool hits(glm::dvec3 o, glm::dvec3 d, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, double t_min,
          double t_max) {
  const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (det == 0.0) return false;  // the ray runs in the triangle's plane: it cannot hide the sample
  const double inv = 1.0 / det;
  const glm::dvec3 s = o - a;
  const double u = glm::dot(s, p) * inv;
  if (u < -kBaryInclusive || u > 1.0 + kBaryInclusive) return false;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) * inv;
  if (v < -kBaryInclusive || u + v > 1.0 + kBaryInclusive) return false;
  const double t = glm::dot(e2, q) * inv;
  return t > t_min && t < t_max;
}

}  // namespace

ReferenceLines reference_visibility(const MeshGeometry& g, const Camera& cam,
                                    const std::vector<FeatureEdge>& features, double step_px) {
  ReferenceLines out;
  const glm::dmat4 vp = cam.view_projection();
  const double W = cam.width, H = cam.height;
  auto screen = [&](glm::dvec4 c) { return glm::dvec2(clip_to_image(c, W, H)); };

  // Faces by the grid cells their image boxes touch; faces reaching behind the eye's plane
  // go in every cell.
  const int gx = std::max(1, int(std::ceil(W / kCellPx))), gy = std::max(1, int(std::ceil(H / kCellPx)));
  std::vector<std::vector<uint32_t>> cells(size_t(gx) * gy);
  std::vector<uint32_t> everywhere;
  for (uint32_t f = 0; f < g.faces.size(); ++f) {
    glm::dvec2 lo(INFINITY), hi(-INFINITY);
    bool behind = false;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec4 c = vp * glm::dvec4(g.positions[g.faces[f][k]], 1.0);
      if (!(c.w > 0.0)) behind = true;
      else lo = glm::min(lo, screen(c)), hi = glm::max(hi, screen(c));
    }
    if (behind) {
      everywhere.push_back(f);
      continue;
    }
    if (hi.x < 0 || hi.y < 0 || lo.x > W || lo.y > H) continue;
    const int x0 = std::clamp(int(lo.x / kCellPx), 0, gx - 1), x1 = std::clamp(int(hi.x / kCellPx), 0, gx - 1);
    const int y0 = std::clamp(int(lo.y / kCellPx), 0, gy - 1), y1 = std::clamp(int(hi.y / kCellPx), 0, gy - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cells[size_t(y) * gx + x].push_back(f);
  }

  const glm::dvec3 toward_eye_ortho = -cam.view_dir();
  auto visible = [&](glm::dvec3 P, glm::dvec2 p, const MeshEdge& e) {
    if (p.x < 0 || p.y < 0 || p.x > W || p.y > H) return false;
    ++out.samples;
    const glm::dvec3 d = cam.orthographic ? toward_eye_ortho : cam.eye - P;
    const double t_max = cam.orthographic ? INFINITY : 1.0;
    auto blocked = [&](uint32_t f) {
      if (f == e.f0 || f == e.f1) return false;
      const glm::uvec3 t = g.faces[f];
      return hits(P, d, g.positions[t[0]], g.positions[t[1]], g.positions[t[2]], kMinRayT, t_max);
    };
    const int cx = std::clamp(int(p.x / kCellPx), 0, gx - 1), cy = std::clamp(int(p.y / kCellPx), 0, gy - 1);
    for (uint32_t f : cells[size_t(cy) * gx + cx])
      if (blocked(f)) return false;
    for (uint32_t f : everywhere)
      if (blocked(f)) return false;
    return true;
  };

  std::vector<uint8_t> vis;
  for (const FeatureEdge& fe : features) {
    const MeshEdge& e = g.edges[fe.edge];
    const glm::dvec3 P0 = g.positions[e.v0], P1 = g.positions[e.v1];
    const glm::dvec4 c0 = vp * glm::dvec4(P0, 1.0), c1 = vp * glm::dvec4(P1, 1.0);
    if (!(c0.w > 0.0) || !(c1.w > 0.0)) {
      ++out.edges_skipped;
      continue;
    }
    const glm::dvec2 A = screen(c0), B = screen(c1);
    const double len = glm::length(B - A);
    const size_t n = size_t(std::clamp(std::ceil(len / step_px), 1.0, 1e6));
    // Screen parameter s -> edge parameter t, perspective-correct (clip w is affine in t).
    auto point = [&](double s) {
      const double t = s * c0.w / ((1.0 - s) * c1.w + s * c0.w);
      return P0 + (P1 - P0) * t;
    };
    // Samples at the middles of n equal pieces (never at a vertex, where the faces around it
    // cannot hide it from a ray that starts there); a run covers its samples' pieces.
    vis.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
      const double s = (double(i) + 0.5) / double(n);
      vis[i] = visible(point(s), A + (B - A) * s, e);
    }
    for (size_t i = 0; i < n;) {
      if (!vis[i]) {
        ++i;
        continue;
      }
      size_t j = i;
      while (j + 1 < n && vis[j + 1]) ++j;
      out.lines.push_back({A + (B - A) * (double(i) / double(n)), A + (B - A) * (double(j + 1) / double(n))});
      i = j + 1;
    }
  }
  return out;
}

}  // namespace inkline::test
