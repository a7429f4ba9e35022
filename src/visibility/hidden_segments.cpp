#include "visibility/hidden_segments.h"

#include <algorithm>
#include <cmath>

#include "core/tolerances.h"
#include "geom/clip.h"

namespace inkline {

std::vector<Segment> hidden_segments(const MeshGeometry& g, const Camera& cam,
                                     const std::vector<FeatureEdge>& edges,
                                     const std::vector<Segment>& visible) {
  // The visible segments of each edge, as (edge, index) sorted.
  std::vector<std::pair<uint32_t, uint32_t>> by_edge;
  by_edge.reserve(visible.size());
  for (size_t i = 0; i < visible.size(); ++i) by_edge.emplace_back(visible[i].edge, uint32_t(i));
  std::sort(by_edge.begin(), by_edge.end());

  const glm::dmat4 vp = cam.view_projection();
  const double W = cam.width, H = cam.height;
  std::vector<Segment> out;
  std::vector<std::pair<double, double>> seen;  // visible intervals of one edge, in s
  for (const FeatureEdge& f : edges) {
    if (f.edge >= g.n_edges()) continue;
    const MeshEdge& e = g.edges[f.edge];
    const std::optional<geom::ClippedEdge> clipped =
        geom::clip_edge(vp * glm::dvec4(g.positions[e.v0], 1.0), vp * glm::dvec4(g.positions[e.v1], 1.0), W, H);
    if (!clipped) continue;
    const geom::ClippedEdge& ce = *clipped;
    const glm::dvec2 A(ce.p0), B(ce.p1);
    const double len = glm::length(B - A);
    if (!(len >= tol::kHiddenMinLengthPx) || !std::isfinite(len)) continue;  // end-on
    double s0 = 0.0, s1 = 1.0;
    if (!geom::clip_box(A, B, glm::dvec2(0.0), glm::dvec2(W, H), s0, s1)) continue;

    seen.clear();
    auto it = std::lower_bound(by_edge.begin(), by_edge.end(), std::make_pair(f.edge, 0u));
    for (; it != by_edge.end() && it->first == f.edge; ++it) {
      const Segment& v = visible[it->second];
      double a = ce.screen_s(v.ta), b = ce.screen_s(v.tb);
      if (a > b) std::swap(a, b);
      if (std::isfinite(a) && std::isfinite(b)) seen.emplace_back(a, b);
    }
    std::sort(seen.begin(), seen.end());

    auto emit = [&](double sa, double sb) {
      if (!(len * (sb - sa) >= tol::kHiddenMinLengthPx)) return;
      Segment seg;
      seg.a = A + (B - A) * sa;
      seg.b = A + (B - A) * sb;
      seg.za = ce.p0.z + (ce.p1.z - ce.p0.z) * sa;
      seg.zb = ce.p0.z + (ce.p1.z - ce.p0.z) * sb;
      seg.ta = sa == 0.0 ? ce.t0 : sa == 1.0 ? ce.t1 : ce.edge_t(sa);  // exact at the ends
      seg.tb = sb == 0.0 ? ce.t0 : sb == 1.0 ? ce.t1 : ce.edge_t(sb);
      seg.edge = f.edge;
      seg.kind = f.kind;
      out.push_back(std::move(seg));
    };
    double from = s0;  // the start of the hidden stretch not yet emitted
    for (const auto& [a, b] : seen) {
      if (a > from) emit(from, std::min(a, s1));
      from = std::max(from, b);
      if (from >= s1) break;
    }
    if (from < s1) emit(from, s1);
  }
  return out;
}

std::vector<Segment> confirmed_hidden(std::vector<Segment> hidden, const IdImage& img, const MeshGeometry& g,
                                      const Camera& cam, const std::vector<FeatureEdge>& features) {
  const glm::dmat4 inv = glm::inverse(cam.view_projection());
  auto unproject = [&](glm::dvec2 p, double z) {
    const glm::dvec4 c = inv * glm::dvec4(2.0 * p.x / cam.width - 1.0, 1.0 - 2.0 * p.y / cam.height, z, 1.0);
    return glm::dvec3(c) / c.w;
  };
  // Whether face f, on the ray N + λ (F − N), covers it in front of λ_edge.
  auto in_front = [&](uint32_t f, glm::dvec3 N, glm::dvec3 D, double lambda_edge) {
    if (f >= g.n_faces()) return false;
    const glm::dvec3 a = g.positions[g.faces[f][0]], b = g.positions[g.faces[f][1]], c = g.positions[g.faces[f][2]];
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double den = glm::dot(n, D);
    if (den == 0.0) return false;
    const double lambda = glm::dot(n, a - N) / den;
    if (!(lambda < lambda_edge - tol::kExactDepthRel)) return false;
    const glm::dvec3 X = N + D * lambda;  // inside the triangle: the same side of each edge
    const double s0 = glm::dot(glm::cross(b - a, X - a), n), s1 = glm::dot(glm::cross(c - b, X - b), n),
                 s2 = glm::dot(glm::cross(a - c, X - c), n);
    return s0 >= 0.0 && s1 >= 0.0 && s2 >= 0.0;
  };
  std::vector<Segment> out;
  for (Segment& s : hidden) {
    const MeshEdge& e = g.edges[s.edge];
    const glm::dvec3 P0 = g.positions[e.v0], U = g.positions[e.v1] - P0;
    const glm::dvec2 a = s.a * glm::dvec2(img.scale_x, img.scale_y), b = s.b * glm::dvec2(img.scale_x, img.scale_y);
    const int n = std::max(1, int(std::ceil(glm::length(b - a) / tol::kScanStepPx)));
    bool confirmed = false;
    for (int i = 0; i <= n && !confirmed; ++i) {
      const double u = double(i) / n;
      const uint32_t id = img.at(int(std::floor(a.x + (b.x - a.x) * u)), int(std::floor(a.y + (b.y - a.y) * u)));
      if (id == IdImage::kBackground) continue;
      const glm::dvec2 p = s.a + (s.b - s.a) * u;  // on the edge [output px]
      const glm::dvec3 N = unproject(p, -1.0), D = unproject(p, 1.0) - N;
      // The edge's point on this ray: the ray's parameter nearest the edge's line.
      const glm::dvec3 w = N - P0;
      const double dd = glm::dot(D, D), du = glm::dot(D, U), uu = glm::dot(U, U);
      const double den = dd * uu - du * du;
      if (!(den > 0.0)) continue;
      const double lambda_edge = (du * glm::dot(U, w) - uu * glm::dot(D, w)) / den;
      if (!img.is_feature(id)) {
        confirmed = in_front(id - 1, N, D, lambda_edge);
      } else if (img.feature_index(id) < features.size()) {  // a line drawn there: its faces
        const MeshEdge& o = g.edges[features[img.feature_index(id)].edge];
        confirmed = in_front(o.f0, N, D, lambda_edge) || (o.f1 != MeshEdge::kNoFace && in_front(o.f1, N, D, lambda_edge));
      }
    }
    if (confirmed) out.push_back(std::move(s));
  }
  return out;
}

}  // namespace inkline
