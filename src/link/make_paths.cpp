#include "link/make_paths.h"

#include <cmath>

#include "link/absorb_parasites.h"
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
    out.paths = link_naive(segments, g, opt.max_gap_px);
    return out;
  }
  CorrectedSegments corrected = correct_overlaps(segments, opt);
  out.merged = corrected.merged;
  AbsorbedSegments kept = absorb_parasites(std::move(corrected.segments), g.edge_mesh, opt.absorb_px);
  out.eliminated = corrected.eliminated + kept.absorbed;
  out.absorbed = kept.absorbed;
  out.paths = link_segments(kept.segments, g, img, features, opt);
  out.absorbed_paths = absorb_parasite_paths(out.paths, opt.absorb_px);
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
