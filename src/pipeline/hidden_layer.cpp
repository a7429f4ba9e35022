#include "pipeline/hidden_layer.h"

#include "core/timer.h"
#include "link/hidden_paths.h"
#include "stylize/hidden_strokes.h"
#include "visibility/exact_visibility.h"
#include "visibility/hidden_segments.h"

namespace inkline {

Layer hidden_layer(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt,
                   const DetectedEdges& detected, const std::vector<Segment>& visible,
                   const IdImage* img, const std::vector<Path>& drawn, FrameStats& st) {
  Timer t;
  std::vector<FeatureEdge> edges = detected.features;
  edges.insert(edges.end(), detected.sharp.begin(), detected.sharp.end());
  std::vector<Segment> seen = visible;  // the sharp edges' visible parts (open meshes) are not drawn
  if (opt.visibility_mode == VisibilityMode::Exact && !detected.sharp.empty()) {
    std::vector<Segment> sharp = exact_visibility(g, cam, detected.sharp, opt.exact);
    seen.insert(seen.end(), sharp.begin(), sharp.end());
  }
  std::vector<Segment> hidden = hidden_segments(g, cam, edges, seen);
  if (img) hidden = confirmed_hidden(std::move(hidden), *img, g, cam, detected.features);
  const HiddenPaths paths = hidden_paths(hidden, g, drawn, opt.link.max_angle_deg);
  Layer layer = make_layer(LayerKind::Hidden, "hidden", hidden_strokes(paths.paths, styles_in_px(opt.style, opt.mm_per_px)));
  layer.edges = opt.detect.kinds;
  st.add_ms("hidden", t.ms());
  st.add_count("hidden.segments", double(hidden.size()));
  st.add_count("hidden.paths", double(paths.paths.size()));
  st.add_count("hidden.length_px", paths.length_px);
  st.add_count("hidden.dropped_on_visible_px", paths.dropped_on_visible_px);
  return layer;
}

}  // namespace inkline
