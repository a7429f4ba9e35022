#include "pipeline/choose_setting.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/math.h"
#include "core/tolerances.h"
#include "geom/clip.h"
#include "link/chain_segments.h"
#include "link/make_paths.h"
#include "particles/segment_grid.h"
#include "silhouette/detect_edges.h"
#include "visibility/exact_visibility.h"
#include "visibility/visible_segments.h"

namespace inkline {
namespace {

// The sample tiles: a lattice of tol::kAccuracyTilePx squares over the image, of which one in
// kAccuracyTileStride along each row is sampled, the rows shifted by kAccuracyTileShift so
// that every part of the image has a sampled tile near it.
struct Tiles {
  int width = 0, height = 0, nx = 0, ny = 0;
  Tiles(int w, int h)
      : width(w), height(h), nx(int(std::ceil(w / tol::kAccuracyTilePx))), ny(int(std::ceil(h / tol::kAccuracyTilePx))) {}
  static bool sampled(int x, int y) { return (x + tol::kAccuracyTileShift * y) % tol::kAccuracyTileStride == 0; }
  size_t count() const {
    size_t n = 0;
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) n += sampled(x, y);
    return n;
  }
  // Calls f(lo, hi) for each sampled tile meeting the box [lo, hi] grown by grow.
  template <class F>
  void each_near(glm::dvec2 lo, glm::dvec2 hi, double grow, F f) const {
    const double t = tol::kAccuracyTilePx;
    const int x0 = std::max(0, int(std::floor((lo.x - grow) / t))), x1 = std::min(nx - 1, int(std::floor((hi.x + grow) / t)));
    const int y0 = std::max(0, int(std::floor((lo.y - grow) / t))), y1 = std::min(ny - 1, int(std::floor((hi.y + grow) / t)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (sampled(x, y))
          f(glm::dvec2(x * t, y * t), glm::dvec2(std::min((x + 1) * t, double(width)), std::min((y + 1) * t, double(height))));
  }
};

using Lines = std::vector<std::vector<glm::dvec2>>;

// Share of a's length inside the tiles within px of b (1 when a has none there), and that
// length: a is sampled every tol::kAccuracySampleStepPx along its pieces clipped to each tile
// (the same points whatever px, so that the share never falls as px grows).
double share_within(const Lines& a, const Lines& b, const Tiles& tiles, double px, double* length) {
  std::vector<glm::dvec2> ba, bb;
  for (const auto& l : b)
    for (size_t i = 0; i + 1 < l.size(); ++i) ba.push_back(l[i]), bb.push_back(l[i + 1]);
  const SegmentGrid grid(ba, bb, std::max(px, 1.0));
  const double step = tol::kAccuracySampleStepPx;
  double inside = 0.0, near = 0.0;
  for (const auto& l : a)
    for (size_t i = 0; i + 1 < l.size(); ++i) {
      const glm::dvec2 p = l[i], q = l[i + 1];
      tiles.each_near(glm::min(p, q), glm::max(p, q), 0.0, [&](glm::dvec2 lo, glm::dvec2 hi) {
        double s0 = 0.0, s1 = 1.0;
        if (!geom::clip_box(p, q, lo, hi, s0, s1)) return;
        const double len = glm::length(q - p) * (s1 - s0);
        if (!(len > 0.0)) return;
        const int n = std::max(1, int(std::ceil(len / step)));
        int hits = 0;
        for (int k = 0; k < n; ++k) {
          const glm::dvec2 x = p + (q - p) * (s0 + (s1 - s0) * (k + 0.5) / n);
          bool hit = false;
          grid.near(x, [&](uint32_t j) { hit = hit || distance_to_segment(x, ba[j], bb[j]) <= px; });
          hits += hit;
        }
        inside += len;
        near += len * hits / n;
      });
    }
  if (length) *length = inside;
  return inside > 0.0 ? near / inside : 1.0;
}

double id_cost_ms(const MeshGeometry& g, const Camera& cam, double k) {
  const double pixels = k * cam.width * k * cam.height;
  return tol::kCostIdMs + (tol::kCostIdNsPerPixel * pixels + tol::kCostIdNsPerFace * double(g.n_faces())) * 1e-6;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

SettingChoice choose_setting(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt, double px,
                             SceneRenderers& renderers, int max_image_side) {
  SettingChoice out;
  const DetectedEdges detected = detect_edges(g, cam, opt.detect);
  out.features = detected.features.size();
  SettingProbe exact;
  if (px < tol::kAccuracyExactBelowPx) {
    out.probes.push_back(exact);
    out.reason = "below " + fmt(tol::kAccuracyExactBelowPx) + " px only the exact mode is asked";
    return out;
  }

  // The exact mode's paths for the feature edges that reach the sample tiles, grown by a fixed
  // margin (the same edges whatever px: the comparison and the exact mode's cost estimate
  // then never change with px but for the distance itself).
  const Tiles tiles(cam.width, cam.height);
  out.sample_tiles = tiles.count();
  const glm::dmat4 vp = cam.view_projection();
  std::vector<FeatureEdge> sample;
  for (const FeatureEdge& f : detected.features) {
    const MeshEdge& e = g.edges[f.edge];
    const auto c = geom::clip_edge(vp * glm::dvec4(g.positions[e.v0], 1.0), vp * glm::dvec4(g.positions[e.v1], 1.0),
                                   cam.width, cam.height);
    if (!c) continue;
    const glm::dvec2 a(c->p0), b(c->p1);
    bool near = false;
    tiles.each_near(glm::min(a, b), glm::max(a, b), tol::kAccuracyTileMarginPx, [&](glm::dvec2, glm::dvec2) { near = true; });
    if (near) sample.push_back(f);
  }
  out.sample_features = sample.size();
  ExactVisibilityStats xs;
  const Lines exact_lines = path_polylines(chain_segments(exact_visibility(g, cam, sample, opt.exact, &xs), g, opt.link.max_angle_deg, opt.link.join_kinds));
  const double per_feature = sample.empty() ? 0.0 : double(xs.candidate_tests) / double(sample.size());
  exact.cost_estimate_ms = (tol::kCostExactNsPerTest * per_feature * double(out.features) +
                            tol::kCostExactNsPerFace * double(g.n_faces())) * 1e-6;

  auto ms = [](double v) { return fmt(std::round(v * 10.0) / 10.0) + " ms"; };
  std::string failed, dearer;  // the id-scales tried and not within px; the first one dearer than exact
  for (double k : {0.5, 1.0, 2.0, 4.0}) {
    if (std::lround(k * std::max(cam.width, cam.height)) > max_image_side) break;
    SettingProbe p;
    p.id_scale = k;
    p.cost_estimate_ms = id_cost_ms(g, cam, k);
    if (p.cost_estimate_ms >= exact.cost_estimate_ms) {  // the exact mode is cheaper, and exact
      dearer = "id-scale " + fmt(k) + " would cost more (modelled " + ms(p.cost_estimate_ms) + ")";
      out.probes.push_back(p);
      break;
    }
    const IdImage img = renderers.ids().render(cam, detected.features, k);
    const VisibleSegments v = visible_segments(img, g, cam, detected.features, opt.visibility);
    const Lines drawn = path_polylines(make_paths(v.segments, g, &img, detected.features, opt.link).paths);
    p.probed = true;
    p.precision = share_within(drawn, exact_lines, tiles, px, nullptr);
    p.recall = share_within(exact_lines, drawn, tiles, px, &out.sample_length_px);
    out.probes.push_back(p);
    const auto share = [](double v) { return fmt(std::floor(v * 1e4) / 1e4); };
    if (p.precision >= tol::kAccuracySampleShare && p.recall >= tol::kAccuracySampleShare) {
      out.mode = VisibilityMode::IdImage;
      out.id_scale = k;
      out.reason = "id-scale " + fmt(k) + ": its lines are within " + fmt(px) + " px of exact on " +
                   std::to_string(out.sample_tiles) + " sample tiles (precision " + share(p.precision) + ", recall " +
                   share(p.recall) + "); modelled " + ms(p.cost_estimate_ms) + " against " +
                   ms(exact.cost_estimate_ms) + " exact";
      if (!failed.empty()) out.reason += "; not within it: " + failed;
      out.probes.push_back(exact);
      return out;
    }
    failed += std::string(failed.empty() ? "id-scale " : ", ") + fmt(k);
  }
  out.probes.push_back(exact);
  out.reason = "exact (modelled " + ms(exact.cost_estimate_ms) + ")";
  std::string why;
  if (!failed.empty()) why = failed + " not within " + fmt(px) + " px on the sample tiles";
  if (!dearer.empty()) why += (why.empty() ? "" : "; ") + dearer;
  if (why.empty()) why = "no id-scale fits the OpenGL image limit";
  out.reason += ": " + why;
  return out;
}

}  // namespace inkline
