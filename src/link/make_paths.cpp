#include "link/make_paths.h"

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
  out.eliminated = corrected.eliminated;
  out.paths = link_segments(corrected.segments, g, img, features, opt);
  return out;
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
