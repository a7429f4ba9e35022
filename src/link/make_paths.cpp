#include "link/make_paths.h"

#include <algorithm>
#include <cmath>

#include "core/tolerances.h"
#include "link/absorb_parasites.h"
#include "link/chain_segments.h"
#include "link/correct_overlaps.h"
#include "link/fit_beziers.h"
#include "link/link_naive.h"
#include "link/link_segments.h"

namespace inkline {

LinkedPaths make_paths(const std::vector<Segment>& segments, const MeshGeometry& g,
                       const IdImage* img, const std::vector<FeatureEdge>& features,
                       const LinkOptions& opt) {
  LinkedPaths out;
  if (opt.mode == LinkMode::Naive) {
    out.paths = link_naive(segments, g, opt.max_gap_px, opt.join_kinds);
    return out;
  }
  if (!img) {  // segments from object space: exact as found, chained with no end moved
    out.paths = chain_segments(segments, g, opt.max_angle_deg, opt.join_kinds);
    return out;
  }
  // The corrections reach no farther than the ID image's own resolution: at id-scale 2 and
  // up they would otherwise merge and drop lines that are both within a pixel of the truth.
  LinkOptions bounded = opt;
  if (opt.absorb_px > 0.0)
    bounded.absorb_px = std::min(opt.absorb_px, tol::kCorrectionReachIdPx / std::min(img->scale_x, img->scale_y));
  CorrectedSegments corrected = correct_overlaps(segments, bounded);
  out.merged = corrected.merged;
  AbsorbedSegments kept = absorb_parasites(std::move(corrected.segments), g.edge_mesh, bounded.absorb_px);
  out.eliminated = corrected.eliminated + kept.absorbed;
  out.absorbed = kept.absorbed;
  out.paths = link_segments(kept.segments, g, img, features, bounded);
  out.absorbed_paths = absorb_parasite_paths(out.paths, bounded.absorb_px);
  return out;
}

Rgba path_colour(size_t i) {
  constexpr double kGoldenTurn = 0.38196601125010515;  // 1 - 1/phi of a turn
  const double h = std::fmod(double(i) * kGoldenTurn, 1.0) * 6.0;  // hue sector, [0, 6)
  const double s = 0.85, v = 0.8;
  const int sector = int(h);
  const double f = h - sector, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (sector % 6) {
    case 0: return {v, t, p, 1.0};
    case 1: return {q, v, p, 1.0};
    case 2: return {p, v, t, 1.0};
    case 3: return {p, q, v, 1.0};
    case 4: return {t, p, v, 1.0};
    default: return {v, p, q, 1.0};
  }
}

std::vector<Stroke> path_strokes(const std::vector<Path>& paths, double width_px, double smooth_px) {
  std::vector<Stroke> strokes;
  strokes.reserve(paths.size());
  FitOptions fit;
  fit.max_error_px = smooth_px;
  for (const Path& p : paths) {
    Stroke st;
    st.closed = p.closed;
    st.width = width_px;
    st.kind = p.kind;
    st.mesh = p.mesh;
    if (smooth_px > 0.0 && p.points.size() >= 2) {
      st.points = fit_beziers(p.points, p.closed, fit);
      st.cubic = st.points.size() >= 4;
    } else {
      st.points = p.points;
    }
    strokes.push_back(std::move(st));
  }
  return strokes;
}

}  // namespace inkline
