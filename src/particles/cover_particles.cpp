#include "particles/cover_particles.h"

#include <algorithm>
#include <limits>
#include <optional>

#include "geom/clip.h"

namespace inkline {

namespace {

/// Half a pixel [ID px]: how far a particle's span reaches beyond its outermost pixel centres.
constexpr double kPixelHalfIdPx = 0.5;

// An edge as the ID image shows it: its visible part's projection [ID px] and direction.
struct EdgeOnScreen {
  geom::ClippedEdge clipped;
  glm::dvec2 p0{0.0}, p1{0.0};  // [ID px], v0 side first
  bool forward = true;
};

bool runs_forward(const MeshGeometry& g, const Camera& cam, const MeshEdge& e, EdgeKind kind) {
  if (kind == EdgeKind::Crease) return true;
  const bool f0_front = is_front_facing(cam, g.face_normals[e.f0], g.positions[g.faces[e.f0][0]]);
  return f0_front;  // silhouette: f0 or f1 is the front face; border: reversed when seen from behind
}

}  // namespace

std::vector<Particle> segment_particles(const std::vector<Segment>& segments, const MeshGeometry& g,
                                        const Camera& cam, const PeriodOf& period_of,
                                        const ParticleOptions& opt) {
  std::vector<Particle> out;
  const glm::dmat4 vp = cam.view_projection();
  for (const Segment& seg : segments) {
    const MeshEdge& e = g.edges[seg.edge];
    Particle q;
    q.edge = seg.edge;
    q.mesh = g.edge_mesh[seg.edge];
    q.kind = seg.kind;
    q.forward = runs_forward(g, cam, e, seg.kind);
    q.period = period_of(q.mesh, q.kind);
    const bool up = seg.ta <= seg.tb;  // the segment runs v0 -> v1
    const glm::dvec2 lo = up ? seg.a : seg.b, hi = up ? seg.b : seg.a;
    const double zlo = up ? seg.za : seg.zb, zhi = up ? seg.zb : seg.za;
    const double tlo = std::min(seg.ta, seg.tb), thi = std::max(seg.ta, seg.tb);
    const auto c = geom::clip_edge(vp * glm::dvec4(g.positions[e.v0], 1.0), vp * glm::dvec4(g.positions[e.v1], 1.0),
                                   cam.width, cam.height);
    if (!c) continue;
    const glm::dvec2 p0(c->p0), p1(c->p1);
    const glm::dvec2 along = p1 - p0;
    if (const double l = glm::length(along); l > 0.0) q.dir = (q.forward ? along : -along) / l;
    if (q.forward) {
      q.t0 = tlo, q.t1 = thi, q.a = lo, q.b = hi, q.za = zlo, q.zb = zhi;
      q.origin_offset_px = glm::length(q.a - p0);
    } else {
      q.t0 = 1.0 - thi, q.t1 = 1.0 - tlo, q.a = hi, q.b = lo, q.za = zhi, q.zb = zlo;
      q.origin_offset_px = glm::length(q.a - p1);
    }
    q.pixels = 0;
    if (q.length() < opt.min_particle_px) continue;
    out.push_back(std::move(q));
  }
  return out;
}

ParticleCover cover_particles(const IdImage& img, const MeshGeometry& g, const Camera& cam,
                              const std::vector<FeatureEdge>& features, const PeriodOf& period_of,
                              const ParticleOptions& opt, bool for_strokes,
                              const std::vector<glm::ivec4>* windows) {
  ParticleCover out;
  const int W = img.width, H = img.height;
  out.label.assign(size_t(W) * size_t(H), -1);
  const glm::dvec2 to_px(1.0 / img.scale_x, 1.0 / img.scale_y);  // ID px -> output px
  const glm::dmat4 vp = cam.view_projection();

  std::vector<std::optional<EdgeOnScreen>> screen(features.size());
  std::vector<uint8_t> screen_done(features.size(), 0);
  auto edge_on_screen = [&](uint32_t k) -> const std::optional<EdgeOnScreen>& {
    if (!screen_done[k]) {
      screen_done[k] = 1;
      const MeshEdge& e = g.edges[features[k].edge];
      const auto c = geom::clip_edge(vp * glm::dvec4(g.positions[e.v0], 1.0),
                                     vp * glm::dvec4(g.positions[e.v1], 1.0), W, H);
      if (c) screen[k] = EdgeOnScreen{*c, glm::dvec2(c->p0), glm::dvec2(c->p1),
                                      runs_forward(g, cam, e, features[k].kind)};
    }
    return screen[k];
  };

  std::vector<int> stack;
  std::vector<int> pixels;
  // The pixels a particle may start from, row by row: the whole image, or the windows.
  std::vector<glm::ivec4> rows{glm::ivec4(0, 0, W - 1, H - 1)};
  if (windows) {
    rows.clear();
    for (const glm::ivec4& w : *windows) {
      const glm::ivec4 c(std::max(w.x, 0), std::max(w.y, 0), std::min(w.z, W - 1), std::min(w.w, H - 1));
      if (c.x <= c.z && c.y <= c.w) rows.push_back(c);
    }
  }
  // One particle from an uncovered feature pixel: its 8-connected set.
  auto cover_from = [&](int start) {
    const uint32_t id = img.ids[size_t(start)];
    if (!img.is_feature(id) || out.label[size_t(start)] != -1) return;
    const uint32_t k = img.feature_index(id);
    if (k >= features.size()) return;
    // The 8-connected set of pixels of this edge.
    const int32_t me = int32_t(out.particles.size());
    pixels.clear();
    stack.assign(1, start);
    out.label[size_t(start)] = me;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      pixels.push_back(p);
      const int x = p % W, y = p / W;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
          const int q = ny * W + nx;
          if (out.label[size_t(q)] != -1 || img.ids[size_t(q)] != id) continue;
          out.label[size_t(q)] = me;
          stack.push_back(q);
        }
    }
    const std::optional<EdgeOnScreen>& es = edge_on_screen(k);
    if (!es) {  // drawn, so never wholly clipped; defined all the same
      for (int p : pixels) out.label[size_t(p)] = -2;
      return;
    }
    // Span: the pixel centres projected onto the edge's line.
    const glm::dvec2 d = es->p1 - es->p0;
    const double dd = glm::dot(d, d);
    double s_min = std::numeric_limits<double>::infinity(), s_max = -s_min;
    int p_min = pixels[0], p_max = pixels[0];
    for (int p : pixels) {
      const glm::dvec2 c(p % W + 0.5, p / W + 0.5);
      const double s = dd > 0.0 ? std::clamp(glm::dot(c - es->p0, d) / dd, 0.0, 1.0) : 0.5;
      if (s < s_min || (s == s_min && p < p_min)) s_min = s, p_min = p;
      if (s > s_max || (s == s_max && p < p_max)) s_max = s, p_max = p;
    }
    // Drawn as strokes, a particle covers its pixels' footprint: the span reaches half a
    // pixel beyond its outermost pixel centres (within the edge), so that a one-pixel
    // particle is a pixel long, not a point. (As the phase's carriers along linked paths,
    // particles keep the centres' span, which measured steadier: docs/accuracy.md.)
    if (for_strokes && dd > 0.0) {
      const double half = kPixelHalfIdPx / std::sqrt(dd);
      s_min = std::max(0.0, s_min - half), s_max = std::min(1.0, s_max + half);
    }
    auto at = [&](double s) { return (es->p0 + d * s) * to_px; };
    auto z_at = [&](double s) { return es->clipped.p0.z + (es->clipped.p1.z - es->clipped.p0.z) * s; };
    auto pixel = [&](int p) { return glm::ivec2(p % W, p / W); };
    Particle q;
    q.edge = features[k].edge;
    q.mesh = g.edge_mesh[q.edge];
    q.kind = features[k].kind;
    q.forward = es->forward;
    q.pixels = uint32_t(pixels.size());
    q.period = period_of(q.mesh, q.kind);
    const double t_lo = es->clipped.edge_t(s_min), t_hi = es->clipped.edge_t(s_max);
    if (q.forward) {
      q.t0 = t_lo, q.t1 = t_hi;
      q.a = at(s_min), q.b = at(s_max), q.za = z_at(s_min), q.zb = z_at(s_max);
      q.begin_pixel = pixel(p_min), q.end_pixel = pixel(p_max);
      q.origin_offset_px = glm::length(q.a - at(0.0));
    } else {
      q.t0 = 1.0 - t_hi, q.t1 = 1.0 - t_lo;
      q.a = at(s_max), q.b = at(s_min), q.za = z_at(s_max), q.zb = z_at(s_min);
      q.begin_pixel = pixel(p_max), q.end_pixel = pixel(p_min);
      q.origin_offset_px = glm::length(q.a - at(1.0));
    }
    const glm::dvec2 along = (es->p1 - es->p0) * to_px;  // v0 -> v1 on screen [output px]
    const double along_len = glm::length(along);
    if (along_len > 0.0) q.dir = (q.forward ? along : -along) / along_len;
    if (q.length() < opt.min_particle_px) {  // §7.2: too short to draw
      ++out.short_dropped;
      out.short_length_px += q.length();
      for (int p : pixels) out.label[size_t(p)] = -2;
      return;
    }
    out.particles.push_back(std::move(q));
  };
  for (const glm::ivec4& r : rows)
    for (int y = r.y; y <= r.w; ++y)
      for (int x = r.x; x <= r.z; ++x) cover_from(y * W + x);

  // Labels of dropped particles were -2 while covering (so that they are not covered
  // again); they are uncovered pixels now. Then the adjacency: pixels of two particles that
  // touch (each pair seen once, from its upper or left pixel).
  if (!for_strokes) {
    for (int32_t& l : out.label) l = l == -2 ? -1 : l;
    return out;
  }
  std::vector<std::pair<int32_t, int32_t>> pairs;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      int32_t& l = out.label[size_t(y) * size_t(W) + size_t(x)];
      if (l == -2) l = -1;
      if (l < 0) continue;
      const int nb[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
      for (const auto& o : nb) {
        const int nx = x + o[0], ny = y + o[1];
        if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
        int32_t m = out.label[size_t(ny) * size_t(W) + size_t(nx)];
        if (m == -2) m = -1;  // (not yet reset: below this pixel)
        if (m < 0 || m == l) continue;
        pairs.emplace_back(l, m);
        pairs.emplace_back(m, l);
      }
    }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (const auto& [p, q] : pairs) out.particles[size_t(p)].adjacent.push_back(uint32_t(q));
  return out;
}

}  // namespace inkline
