#include "visibility/exact_visibility.h"

#include <algorithm>
#include <cmath>

#include "core/parallel.h"
#include "core/tolerances.h"
#include "geom/clip.h"
#include "geom/predicates.h"

namespace inkline {
namespace {

using geom::Orientation;

// Fewer feature edges or faces than these to a chunk are not worth a thread.
constexpr size_t kMinEdgesPerChunk = 64;
constexpr size_t kMinFacesPerChunk = 4096;

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// Sutherland–Hodgman against one homogeneous half-space dist(c) >= 0.
template <class Dist>
std::vector<glm::dvec4> clip_polygon(const std::vector<glm::dvec4>& in, Dist dist) {
  std::vector<glm::dvec4> out;
  const size_t n = in.size();
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec4& p = in[i];
    const glm::dvec4& q = in[(i + 1) % n];
    const double dp = dist(p), dq = dist(q);
    if (dp >= 0) out.push_back(p);
    if ((dp >= 0) != (dq >= 0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return out;
}

// The projected (near-clipped) faces, indexed by an image-space grid of cells.
struct Occluders {
  std::vector<uint32_t> start;     // polygon k: verts[start[k] .. start[k + 1])
  std::vector<glm::dvec2> verts;   // [output px]
  std::vector<uint32_t> face;      // the face of polygon k
  std::vector<Orientation> orient; // its winding in the image
  std::vector<glm::dvec2> lo, hi;  // its image bounding box
  // Grid: cell (i, j) lists polygons cell_items[cell_start[c] .. cell_start[c + 1]).
  int gx = 1, gy = 1;
  double cell = 1.0;  // [output px]
  std::vector<uint32_t> cell_start, cell_items;

  int cx(double x) const { return std::clamp(int(std::floor(x / cell)), 0, gx - 1); }
  int cy(double y) const { return std::clamp(int(std::floor(y / cell)), 0, gy - 1); }
};

Occluders build_occluders(const MeshGeometry& g, const Camera& cam, const glm::dmat4& vp,
                          const ExactVisibilityOptions& opt) {
  const double W = cam.width, H = cam.height;
  // Each face is projected on its own: chunks of faces on the threads, joined in order.
  const Chunks chunks = split_work(g.n_faces(), kMinFacesPerChunk);
  std::vector<Occluders> part(chunks.count);
  run_chunks(chunks, [&](size_t chunk) {
    Occluders& occ = part[chunk];
    occ.start.push_back(0);
    std::vector<glm::dvec4> poly;
    for (size_t f = chunks.begin(chunk); f < chunks.end(chunk); ++f) {
      poly.clear();
      for (int k = 0; k < 3; ++k) poly.push_back(vp * glm::dvec4(g.positions[g.faces[f][k]], 1.0));
      // Near plane (z >= -w), and w > 0 for perspective.
      poly = clip_polygon(poly, [](const glm::dvec4& c) { return c.z + c.w; });
      if (!cam.orthographic && poly.size() >= 3)
        poly = clip_polygon(poly, [](const glm::dvec4& c) { return c.w - tol::kMinClipW; });
      if (poly.size() < 3) continue;
      const size_t base = occ.verts.size();
      glm::dvec2 lo(INFINITY), hi(-INFINITY);
      for (const auto& c : poly) {
        const glm::dvec2 p(clip_to_image(c, W, H));
        occ.verts.push_back(p);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      const size_t n = occ.verts.size() - base;
      // Winding: the first non-collinear fan triangle; all collinear = edge-on (covers nothing).
      Orientation o = Orientation::Collinear;
      for (size_t i = 1; i + 1 < n && o == Orientation::Collinear; ++i)
        o = geom::orient2d(occ.verts[base], occ.verts[base + i], occ.verts[base + i + 1]);
      const bool outside = hi.x < 0 || hi.y < 0 || lo.x > W || lo.y > H;
      if (o == Orientation::Collinear || outside || !std::isfinite(lo.x + lo.y + hi.x + hi.y)) {
        occ.verts.resize(base);
        continue;
      }
      occ.start.push_back(uint32_t(occ.verts.size()));
      occ.face.push_back(uint32_t(f));
      occ.orient.push_back(o);
      occ.lo.push_back(lo);
      occ.hi.push_back(hi);
    }
  });
  Occluders occ = std::move(part[0]);
  for (size_t c = 1; c < chunks.count; ++c) {
    const Occluders& q = part[c];
    const uint32_t offset = uint32_t(occ.verts.size());
    for (size_t k = 1; k < q.start.size(); ++k) occ.start.push_back(offset + q.start[k]);
    occ.verts.insert(occ.verts.end(), q.verts.begin(), q.verts.end());
    occ.face.insert(occ.face.end(), q.face.begin(), q.face.end());
    occ.orient.insert(occ.orient.end(), q.orient.begin(), q.orient.end());
    occ.lo.insert(occ.lo.end(), q.lo.begin(), q.lo.end());
    occ.hi.insert(occ.hi.end(), q.hi.begin(), q.hi.end());
  }
  part = {};

  // Grid over the image, by counting then filling.
  const size_t np = occ.face.size();
  const int per_side = std::clamp(int(std::sqrt(double(np))), opt.min_cells_per_side,
                                  opt.max_cells_per_side);
  occ.cell = std::max(W, H) / per_side;
  occ.gx = std::max(1, int(std::ceil(W / occ.cell)));
  occ.gy = std::max(1, int(std::ceil(H / occ.cell)));
  occ.cell_start.assign(size_t(occ.gx) * occ.gy + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<uint32_t> fill;
    if (pass == 1) {
      for (size_t c = 1; c < occ.cell_start.size(); ++c) occ.cell_start[c] += occ.cell_start[c - 1];
      occ.cell_items.resize(occ.cell_start.back());
      fill.assign(occ.cell_start.begin(), occ.cell_start.end() - 1);
    }
    for (size_t k = 0; k < np; ++k) {
      const int x0 = occ.cx(occ.lo[k].x), x1 = occ.cx(occ.hi[k].x);
      const int y0 = occ.cy(occ.lo[k].y), y1 = occ.cy(occ.hi[k].y);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const size_t c = size_t(y) * occ.gx + x;
          if (pass == 0) ++occ.cell_start[c + 1];
          else occ.cell_items[fill[c]++] = uint32_t(k);
        }
    }
  }
  return occ;
}

// Whether m lies strictly inside polygon k (exact orientation tests).
bool strictly_inside(const Occluders& occ, size_t k, glm::dvec2 m) {
  if (m.x <= occ.lo[k].x || m.x >= occ.hi[k].x || m.y <= occ.lo[k].y || m.y >= occ.hi[k].y)
    return false;
  const uint32_t b = occ.start[k], e = occ.start[k + 1];
  for (uint32_t i = b; i < e; ++i) {
    const glm::dvec2 p = occ.verts[i], q = occ.verts[i + 1 == e ? b : i + 1];
    if (p == q) continue;  // a repeated vertex from clipping
    if (geom::orient2d(p, q, m) != occ.orient[k]) return false;
  }
  return true;
}

}  // namespace

std::vector<Segment> exact_visibility(const MeshGeometry& g, const Camera& cam,
                                      const std::vector<FeatureEdge>& features,
                                      const ExactVisibilityOptions& opt,
                                      ExactVisibilityStats* stats) {
  ExactVisibilityStats st;
  const glm::dmat4 vp = cam.view_projection();
  const double W = cam.width, H = cam.height;
  const Occluders occ = build_occluders(g, cam, vp, opt);
  st.occluders = occ.face.size();
  const glm::dvec3 view_dir = cam.view_dir();
  const double ortho_eps = tol::kExactDepthRel * std::abs(cam.far_plane - cam.near_plane);

  // Feature edges at each vertex, for the neighbour lists.
  std::vector<std::pair<uint32_t, uint32_t>> at_vertex;  // (vertex, edge)
  for (const FeatureEdge& f : features) {
    at_vertex.emplace_back(g.edges[f.edge].v0, f.edge);
    at_vertex.emplace_back(g.edges[f.edge].v1, f.edge);
  }
  std::sort(at_vertex.begin(), at_vertex.end());

  // Each feature edge is decided on its own: chunks of them run on the threads, each with its
  // own scratch, output and counts, joined in chunk order (the same result on any thread count).
  const Chunks chunks = split_work(features.size(), kMinEdgesPerChunk);
  std::vector<std::vector<Segment>> chunk_out(chunks.count);
  std::vector<ExactVisibilityStats> chunk_st(chunks.count);
  run_chunks(chunks, [&](size_t chunk) {
    std::vector<Segment>& out = chunk_out[chunk];
    ExactVisibilityStats& st = chunk_st[chunk];
    std::vector<uint32_t> stamp(occ.face.size(), 0xffffffffu);
    std::vector<uint32_t> cand;
    std::vector<double> breaks;
    for (size_t k = chunks.begin(chunk); k < chunks.end(chunk); ++k) {
      const MeshEdge& e = g.edges[features[k].edge];
      const glm::dvec3 P0 = g.positions[e.v0], P1 = g.positions[e.v1];
      const glm::dvec4 c0 = vp * glm::dvec4(P0, 1.0), c1 = vp * glm::dvec4(P1, 1.0);

      // Clip the edge to the near and far planes and the eye's front (geom::clip_edge), then
      // to the image.
      const std::optional<geom::ClippedEdge> clipped = geom::clip_edge(c0, c1, W, H);
      if (!clipped) continue;
      const geom::ClippedEdge& ce = *clipped;
      const double t0 = ce.t0, t1 = ce.t1;
      const glm::dvec3 p0 = ce.p0, p1 = ce.p1;
      const glm::dvec2 A(p0), B(p1), AB = B - A;
      const double len2 = glm::dot(AB, AB);
      if (!(len2 > 0.0) || !std::isfinite(len2)) continue;  // seen end-on: no segment
      double s0 = 0.0, s1 = 1.0;
      if (!geom::clip_box(A, B, glm::dvec2(0.0), glm::dvec2(W, H), s0, s1)) continue;
      if (std::sqrt(len2) * (s1 - s0) < tol::kExactMinLengthPx) continue;

      // Screen parameter s -> edge parameter t (perspective-correct), and back.
      auto edge_t = [&](double s) { return ce.edge_t(s); };
      auto screen_s = [&](double t) { return ce.screen_s(t); };

      // Candidate occluders: the polygons in the cells under the edge's bounding box.
      const glm::dvec2 ea = A + AB * s0, eb = A + AB * s1;
      cand.clear();
      for (int y = occ.cy(std::min(ea.y, eb.y)); y <= occ.cy(std::max(ea.y, eb.y)); ++y)
        for (int x = occ.cx(std::min(ea.x, eb.x)); x <= occ.cx(std::max(ea.x, eb.x)); ++x) {
          const size_t c = size_t(y) * occ.gx + x;
          for (uint32_t i = occ.cell_start[c]; i < occ.cell_start[c + 1]; ++i) {
            const uint32_t p = occ.cell_items[i];
            if (stamp[p] == k) continue;
            stamp[p] = uint32_t(k);
            const uint32_t f = occ.face[p];
            if (f == e.f0 || f == e.f1) continue;  // the edge's own faces
            if (occ.hi[p].x < std::min(ea.x, eb.x) || occ.lo[p].x > std::max(ea.x, eb.x) ||
                occ.hi[p].y < std::min(ea.y, eb.y) || occ.lo[p].y > std::max(ea.y, eb.y))
              continue;
            cand.push_back(p);
          }
        }
      st.candidate_tests += cand.size();

      // Split where the edge crosses a candidate's boundary or pierces its plane.
      breaks.assign({s0, s1});
      auto add = [&](double s) {
        if (s > s0 && s < s1) breaks.push_back(s);
      };
      auto along = [&](glm::dvec2 c) { return glm::dot(c - A, AB) / len2; };
      for (uint32_t p : cand) {
        const uint32_t b = occ.start[p], en = occ.start[p + 1];
        for (uint32_t i = b; i < en; ++i) {
          const glm::dvec2 c = occ.verts[i], d = occ.verts[i + 1 == en ? b : i + 1];
          if (!geom::segments_intersect(A, B, c, d)) continue;
          const Orientation oc = geom::orient2d(A, B, c), od = geom::orient2d(A, B, d);
          if (oc == Orientation::Collinear) add(along(c));
          if (od == Orientation::Collinear) add(along(d));
          if (oc != Orientation::Collinear && od != Orientation::Collinear)
            add(cross2(c - A, d - c) / cross2(AB, d - c));
        }
        const uint32_t f = occ.face[p];
        const glm::dvec3 n = g.face_normals[f], v = g.positions[g.faces[f][0]];
        const double d0 = glm::dot(n, P0 - v), d1 = glm::dot(n, P1 - v);
        if ((d0 < 0) != (d1 < 0) && d0 != d1) {
          const double t = d0 / (d0 - d1);
          if (t > t0 && t < t1) add(screen_s(t));
        }
      }
      std::sort(breaks.begin(), breaks.end());
      breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());

      // Decide each piece by a depth test at its midpoint.
      auto hidden_at = [&](double s) {
        const glm::dvec2 m = A + AB * s;
        const glm::dvec3 P = P0 + (P1 - P0) * edge_t(s);
        for (uint32_t p : cand) {
          if (!strictly_inside(occ, p, m)) continue;
          const uint32_t f = occ.face[p];
          const glm::dvec3 n = g.face_normals[f], v = g.positions[g.faces[f][0]];
          if (cam.orthographic) {
            const double den = glm::dot(n, view_dir);
            if (den != 0.0 && glm::dot(n, P - v) / den > ortho_eps) return true;
          } else {
            const glm::dvec3 D = P - cam.eye;
            const double den = glm::dot(n, D);
            if (den != 0.0) {
              const double lambda = glm::dot(n, v - cam.eye) / den;
              if (lambda > 0.0 && lambda < 1.0 - tol::kExactDepthRel) return true;
            }
          }
        }
        return false;
      };

      auto emit = [&](double sa, double sb) {
        if (std::sqrt(len2) * (sb - sa) < tol::kExactMinLengthPx) return;
        Segment seg;
        seg.a = A + AB * sa;
        seg.b = A + AB * sb;
        seg.za = p0.z + (p1.z - p0.z) * sa;
        seg.zb = p0.z + (p1.z - p0.z) * sb;
        seg.ta = edge_t(sa);
        seg.tb = edge_t(sb);
        seg.edge = features[k].edge;
        seg.kind = features[k].kind;
        for (uint32_t vtx : {e.v0, e.v1}) {
          auto it = std::lower_bound(at_vertex.begin(), at_vertex.end(), std::make_pair(vtx, 0u));
          for (; it != at_vertex.end() && it->first == vtx; ++it)
            if (it->second != seg.edge) seg.neighbours.push_back(it->second);
        }
        std::sort(seg.neighbours.begin(), seg.neighbours.end());
        seg.neighbours.erase(std::unique(seg.neighbours.begin(), seg.neighbours.end()),
                             seg.neighbours.end());
        out.push_back(std::move(seg));
      };

      double run_start = -1.0;
      for (size_t i = 0; i + 1 < breaks.size(); ++i) {
        ++st.intervals;
        const bool vis = !hidden_at(0.5 * (breaks[i] + breaks[i + 1]));
        if (vis && run_start < 0) run_start = breaks[i];
        if (!vis && run_start >= 0) {
          emit(run_start, breaks[i]);
          run_start = -1.0;
        }
      }
      if (run_start >= 0) emit(run_start, breaks.back());
    }
  });
  std::vector<Segment> out;
  for (size_t c = 0; c < chunks.count; ++c) {
    out.insert(out.end(), std::make_move_iterator(chunk_out[c].begin()),
               std::make_move_iterator(chunk_out[c].end()));
    st.candidate_tests += chunk_st[c].candidate_tests;
    st.intervals += chunk_st[c].intervals;
  }
  if (stats) *stats = st;
  return out;
}

}  // namespace inkline
