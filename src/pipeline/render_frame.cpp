#include "pipeline/render_frame.h"

#include "link/make_paths.h"
#include "link/path_stats.h"
#include "stylize/segment_paths.h"
#include "stylize/stylize_paths.h"

namespace inkline {
namespace {

// Each visible segment its own stroke (before linking; unused since src/link/).
[[maybe_unused]] Layer segment_strokes(const std::vector<Segment>& segments, double width) {
  Layer layer{"lines", {}};
  layer.strokes.reserve(segments.size());
  for (const Segment& s : segments) {
    Stroke st;
    st.points = {s.a, s.b};
    st.width = width;
    st.kind = s.kind;
    layer.strokes.push_back(std::move(st));
  }
  return layer;
}

}  // namespace

FrameResult render_frame(const MeshGeometry& g, IdRenderer& ids, const Camera& cam,
                         const FrameOptions& opt, int frame_number, HatchRenderer* hatch) {
  FrameResult out;
  FrameStats& st = out.stats;
  st.frame = frame_number;
  Timer t;

  const DetectedEdges detected = detect_edges(g, cam, opt.detect);
  st.add_ms("detect", t.ms());

  VisibleSegments visible;
  IdImage id_image;
  if (opt.visibility_mode == VisibilityMode::Exact) {  // object space: no ID image
    t.restart();
    visible.segments = exact_visibility(g, cam, detected.features, opt.exact);
    st.add_ms("visibility", t.ms());
  } else {
  t.restart();
  id_image = ids.render(cam, g, detected.features, opt.id_scale);
  st.add_ms("id_image", t.ms());

  t.restart();
  visible = visible_segments(id_image, g, cam, detected.features, opt.visibility);
  st.add_ms("visibility", t.ms());
  }

  out.frame.number = frame_number;
  out.frame.width = cam.width;
  out.frame.height = cam.height;
  t.restart();  // overlap correction + linking (or the naive chaining)
  const bool has_ids = opt.visibility_mode != VisibilityMode::Exact;
  LinkedPaths linked = make_paths(visible.segments, g, has_ids ? &id_image : nullptr,
                                  detected.features, opt.link);
  out.paths = std::move(linked.paths);
  st.add_ms("link", t.ms());
  t.restart();
  out.frame.layers.push_back({"lines", path_strokes(out.paths, opt.line_width_px, opt.link.smooth_px)});
  st.add_ms("smooth", t.ms());
  if (opt.style.enabled) {  // stylize: the lines layer drawn with the chosen styles
    t.restart();
    out.frame.layers.back().strokes =
        stylize_paths(out.paths, style_frame(g, cam), opt.style);
    st.add_ms("stylize", t.ms());
  }

  if (opt.hatch.enabled) {  // hatching (pen-and-ink §3): under the lines, stopping at them
    t.restart();
    std::unique_ptr<HatchRenderer> own;
    if (!hatch) hatch = (own = std::make_unique<HatchRenderer>(g, opt.hatch.tone)).get();
    std::vector<Stroke> drawn;
    for (const Layer& l : out.frame.layers) drawn.insert(drawn.end(), l.strokes.begin(), l.strokes.end());
    HatchFrame h = hatch_frame(g, *hatch, cam, drawn, opt.hatch, st);
    st.add_ms("hatch", t.ms());
    st.add_count("hatch_strokes", double(h.strokes.size()));
    st.add_count("tone_error", h.tone_error);
    out.frame.layers.insert(out.frame.layers.begin(), std::move(h.layer));
    out.hatch_strokes = std::move(h.strokes);
  }

  st.add_count("faces", double(g.n_faces()));
  st.add_count("edges", double(g.n_edges()));
  st.add_count("silhouette_edges", double(detected.silhouette));
  st.add_count("border_edges", double(detected.border));
  st.add_count("crease_edges", double(detected.crease));
  st.add_count("edges_in_L", double(visible.edges_in_L));
  st.add_count("segments", double(visible.segments.size()));
  const PathStats ps = path_stats(out.paths);
  st.add_count("segments_merged", double(linked.merged));
  st.add_count("segments_eliminated", double(linked.eliminated));
  st.add_count("paths", double(ps.paths));
  st.add_count("closed_paths", double(ps.closed_paths));
  st.add_count("zigzags", double(ps.zigzags));
  st.add_count("path_length_px.median", ps.median_length_px);
  st.add_count("path_length_px.max", ps.max_length_px);
  out.segments = std::move(visible.segments);
  return out;
}

}  // namespace inkline
