#include "silhouette/detect_edges.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/math.h"
#include "core/random.h"

namespace inkline {
namespace {

// An edge's kind, docs/design.md's definitions; front(f) says whether face f faces the eye.
template <class Front>
EdgeKind classify(const MeshEdge& e, double crease_cos, Front&& front) {
  if (e.f1 == MeshEdge::kNoFace) return EdgeKind::Border;
  const bool a = front(e.f0), b = front(e.f1);
  if (a != b) return EdgeKind::Silhouette;
  if (a && e.normal_cos < crease_cos) return EdgeKind::Crease;
  return EdgeKind::None;
}

void count(DetectedEdges& out, EdgeKind kind) {
  if (kind == EdgeKind::Silhouette) ++out.silhouette;
  else if (kind == EdgeKind::Border) ++out.border;
  else if (kind == EdgeKind::Crease) ++out.crease;
}

DetectedEdges brute_force(const MeshGeometry& g, const Camera& cam, const DetectOptions& opt,
                          double crease_cos) {
  std::vector<uint8_t> front(g.n_faces());
  for (size_t f = 0; f < g.n_faces(); ++f)
    front[f] = is_front_facing(cam, g.face_normals[f], g.positions[g.faces[f][0]]);
  DetectedEdges out;
  for (size_t i = 0; i < g.n_edges(); ++i) {
    const EdgeKind kind = classify(g.edges[i], crease_cos, [&](uint32_t f) { return front[f] != 0; });
    count(out, kind);
    if (kind == EdgeKind::Silhouette) out.silhouette_edges.push_back(uint32_t(i));
    if (any(kind & opt.kinds)) out.features.push_back({uint32_t(i), kind});
  }
  out.edges_tested = g.n_edges();
  return out;
}

// Markosian et al.'s search (hybrid paper §2): some edges tested, the silhouettes found
// followed to the edges around their ends. x is g's edge index.
class RandomSearch {
 public:
  RandomSearch(const MeshGeometry& g, const EdgeIndex& x, const Camera& cam, double crease_cos)
      : g_(g), x_(x), cam_(cam), crease_cos_(crease_cos), facing_(g.n_faces(), 0),
        mark_(g.n_edges(), 0), walked_(g.positions.size(), 0) {}

  // Tests edge i once; a silhouette found is followed (walk).
  void test(uint32_t i) {
    if (mark_[i]) return;
    const EdgeKind kind = classify(g_.edges[i], crease_cos_, [this](uint32_t f) { return front(f); });
    mark_[i] = uint8_t(1 | uint8_t(kind) << 1);
    ++tested_;
    if (kind == EdgeKind::Silhouette) walk_.push_back(i);
  }

  // Along the contour: the edges around each end of every silhouette edge found, until none
  // is left (each silhouette loop touched is so found whole).
  void walk() {
    while (!walk_.empty()) {
      const MeshEdge& e = g_.edges[walk_.back()];
      walk_.pop_back();
      for (uint32_t v : {e.v0, e.v1}) {
        if (walked_[v]) continue;  // each vertex's edges once
        walked_[v] = 1;
        for (uint32_t k = x_.vertex_edge_offsets[v]; k < x_.vertex_edge_offsets[v + 1]; ++k) test(x_.vertex_edges[k]);
      }
    }
  }

  // The edges of every kind found, by index.
  DetectedEdges result(EdgeKind kinds) const {
    DetectedEdges out;
    out.edges_tested = tested_;
    const size_t n = mark_.size();
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {  // 8 at a time: most edges are of no kind
      uint64_t w;
      std::memcpy(&w, &mark_[i], 8);
      if (w & 0xfefefefefefefefeull)
        for (size_t k = i; k < i + 8; ++k) add(out, uint32_t(k), kinds);
    }
    for (; i < n; ++i) add(out, uint32_t(i), kinds);
    return out;
  }

 private:
  bool front(uint32_t f) {
    uint8_t& s = facing_[f];  // 0 not known yet, 1 back, 2 front
    if (s == 0) s = is_front_facing(cam_, g_.face_normals[f], g_.positions[g_.faces[f][0]]) ? 2 : 1;
    return s == 2;
  }
  void add(DetectedEdges& out, uint32_t i, EdgeKind kinds) const {
    const EdgeKind kind = EdgeKind(mark_[i] >> 1);
    if (kind == EdgeKind::None) return;
    count(out, kind);
    if (kind == EdgeKind::Silhouette) out.silhouette_edges.push_back(i);
    if (any(kind & kinds)) out.features.push_back({i, kind});
  }

  const MeshGeometry& g_;
  const EdgeIndex& x_;
  const Camera& cam_;
  const double crease_cos_;
  std::vector<uint8_t> facing_;
  std::vector<uint8_t> mark_;    // per edge: 0 untested, else 1 | kind << 1
  std::vector<uint8_t> walked_;  // per vertex: its edges were tested by the walk
  std::vector<uint32_t> walk_;   // silhouette edges whose ends are still to walk
  size_t tested_ = 0;
};

DetectedEdges randomized(const MeshGeometry& g, const EdgeIndex& x, const Camera& cam,
                         const DetectOptions& opt, double crease_cos,
                         const std::vector<uint32_t>& previous, uint64_t seed) {
  const size_t n = g.n_edges();
  RandomSearch search(g, x, cam, crease_cos);
  // Borders and crease candidates (view-independent): every one, as the brute force does.
  for (uint32_t i : x.by_sharpness) {
    if (!(sharpness_key(g.edges[i]) < crease_cos) && g.edges[i].f1 != MeshEdge::kNoFace) break;
    search.test(i);
  }
  for (uint32_t i : previous)
    if (i < n) search.test(i);
  const double share = std::clamp(opt.random_fraction, 0.0, 1.0);  // NaN: the walk alone
  const uint64_t draws = n == 0 || !(share > 0.0) ? 0 : uint64_t(std::llround(share * double(n)));
  SplitMix64 rng(seed);
  for (uint64_t k = 0; k < draws; ++k) search.test(uint32_t(((rng.next() >> 32) * n) >> 32));  // uniform in [0, n)
  search.walk();
  return search.result(opt.kinds);
}

// The sharp edges between two back faces (DetectedEdges::sharp), by index.
std::vector<FeatureEdge> back_sharp_edges(const MeshGeometry& g, const Camera& cam, double crease_cos) {
  std::vector<uint8_t> front(g.n_faces(), 2);  // 2: not known yet
  auto is_front = [&](uint32_t f) {
    if (front[f] == 2) front[f] = is_front_facing(cam, g.face_normals[f], g.positions[g.faces[f][0]]) ? 1 : 0;
    return front[f] == 1;
  };
  std::vector<FeatureEdge> out;
  for (size_t i = 0; i < g.n_edges(); ++i) {
    const MeshEdge& e = g.edges[i];
    if (e.f1 == MeshEdge::kNoFace || !(e.normal_cos < crease_cos)) continue;
    if (!is_front(e.f0) && !is_front(e.f1)) out.push_back({uint32_t(i), EdgeKind::Crease});
  }
  return out;
}

DetectedEdges detect(const MeshGeometry& g, const Camera& cam, const DetectOptions& opt,
                     const std::vector<uint32_t>& previous_silhouette, uint64_t seed, double crease_cos) {
  if (opt.method != DetectMethod::Random || previous_silhouette.empty())
    return brute_force(g, cam, opt, crease_cos);
  if (has_edge_index(g))
    return randomized(g, g.edge_index, cam, opt, crease_cos, previous_silhouette, seed);
  const EdgeIndex x = make_edge_index(g);  // geometry built by hand
  if (x.by_sharpness.size() != g.n_edges()) return brute_force(g, cam, opt, crease_cos);
  return randomized(g, x, cam, opt, crease_cos, previous_silhouette, seed);
}

}  // namespace

uint64_t detect_seed(int frame_number) {
  return mix64(uint64_t(int64_t(frame_number)) ^ 0x51a7'0e77'ed9e'5eedull);
}

DetectedEdges detect_edges(const MeshGeometry& g, const Camera& cam, const DetectOptions& opt,
                           const std::vector<uint32_t>& previous_silhouette, uint64_t seed) {
  const double crease_cos = std::cos(radians(opt.crease_angle_deg));
  DetectedEdges out = detect(g, cam, opt, previous_silhouette, seed, crease_cos);
  if (opt.hidden && any(opt.kinds & EdgeKind::Crease)) out.sharp = back_sharp_edges(g, cam, crease_cos);
  return out;
}

double image_length_px(const MeshGeometry& g, const Camera& cam, const std::vector<uint32_t>& edges) {
  const glm::dmat4 vp = cam.view_projection();
  double sum = 0.0;
  for (uint32_t i : edges) {
    if (i >= g.n_edges()) continue;
    const glm::dvec4 a = vp * glm::dvec4(g.positions[g.edges[i].v0], 1.0);
    const glm::dvec4 b = vp * glm::dvec4(g.positions[g.edges[i].v1], 1.0);
    if (!(a.w > 0.0) || !(b.w > 0.0)) continue;
    const glm::dvec3 pa = clip_to_image(a, cam.width, cam.height), pb = clip_to_image(b, cam.width, cam.height);
    sum += glm::length(glm::dvec2(pb - pa));
  }
  return sum;
}

}  // namespace inkline
