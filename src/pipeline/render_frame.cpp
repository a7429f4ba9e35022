#include "pipeline/render_frame.h"

#include "link/make_paths.h"
#include "link/path_stats.h"
#include "stylize/stylize_paths.h"

namespace inkline {
namespace {

// Visible segments of the feature edges: from the ID reference image (the paper's method;
// the image is kept for linking's neighbourhood search), or exactly in object space.
VisibleSegments find_visible(const MeshGeometry& g, IdRenderer& ids, const Camera& cam,
                             const DetectedEdges& detected, const FrameOptions& opt,
                             IdImage& id_image, FrameStats& st) {
  Timer t;
  if (opt.visibility_mode == VisibilityMode::Exact) {
    VisibleSegments v;
    v.segments = exact_visibility(g, cam, detected.features, opt.exact);
    st.add_ms("visibility", t.ms());
    return v;
  }
  id_image = ids.render(cam, g, detected.features, opt.id_scale);
  st.add_ms("id_image", t.ms());
  t.restart();
  VisibleSegments v = visible_segments(id_image, g, cam, detected.features, opt.visibility);
  st.add_ms("visibility", t.ms());
  return v;
}

void add_counts(FrameStats& st, const MeshGeometry& g, const DetectedEdges& detected,
                const VisibleSegments& visible, const LinkedPaths& linked) {
  st.add_count("faces", double(g.n_faces()));
  st.add_count("edges", double(g.n_edges()));
  st.add_count("silhouette_edges", double(detected.silhouette));
  st.add_count("border_edges", double(detected.border));
  st.add_count("crease_edges", double(detected.crease));
  st.add_count("edges_in_L", double(visible.edges_in_L));
  st.add_count("segments", double(visible.segments.size()));
  const PathStats ps = path_stats(linked.paths);
  st.add_count("segments_merged", double(linked.merged));
  st.add_count("segments_eliminated", double(linked.eliminated));
  st.add_count("segments_absorbed", double(linked.absorbed));
  st.add_count("paths_absorbed", double(linked.absorbed_paths));
  st.add_count("paths", double(ps.paths));
  st.add_count("closed_paths", double(ps.closed_paths));
  st.add_count("zigzags", double(ps.zigzags));
  st.add_count("path_length_px.median", ps.median_length_px);
  st.add_count("path_length_px.max", ps.max_length_px);
}

}  // namespace

FrameResult render_frame(const MeshGeometry& g, IdRenderer& ids, const Camera& cam,
                         const FrameOptions& opt, int frame_number, HatchRenderer* hatch) {
  FrameResult out;
  FrameStats& st = out.stats;
  st.frame = frame_number;
  out.frame.number = frame_number;
  out.frame.width = cam.width;
  out.frame.height = cam.height;
  Timer t;

  const DetectedEdges detected = detect_edges(g, cam, opt.detect);
  st.add_ms("detect", t.ms());

  IdImage id_image;
  VisibleSegments visible = find_visible(g, ids, cam, detected, opt, id_image, st);

  t.restart();  // overlap correction + linking (or the naive chaining)
  const bool has_ids = opt.visibility_mode == VisibilityMode::IdImage;
  LinkedPaths linked = make_paths(visible.segments, g, has_ids ? &id_image : nullptr,
                                  detected.features, opt.link);
  st.add_ms("link", t.ms());

  t.restart();  // the lines layer: plain pen strokes, or the chosen styles (hybrid §6)
  Layer lines{"lines", {}};
  if (opt.style.enabled) {
    lines.strokes = stylize_paths(linked.paths, style_frame(g, cam), opt.style);
    st.add_ms("stylize", t.ms());
  } else {
    lines.strokes = path_strokes(linked.paths, opt.line_width_px, opt.link.smooth_px);
    if (opt.color_paths)
      for (size_t i = 0; i < lines.strokes.size(); ++i) lines.strokes[i].color = path_colour(i);
    st.add_ms("smooth", t.ms());
  }
  out.frame.layers.push_back(std::move(lines));

  if (opt.hatch.enabled) {  // hatching (pen-and-ink §3): under the lines, stopping at them
    t.restart();
    std::unique_ptr<HatchRenderer> own;
    if (!hatch) hatch = (own = std::make_unique<HatchRenderer>(g, opt.hatch.tone)).get();
    HatchFrame h = hatch_frame(g, *hatch, cam, out.frame.layers.front().strokes, opt.hatch, st);
    st.add_ms("hatch", t.ms());
    st.add_count("hatch_strokes", double(h.strokes.size()));
    st.add_count("tone_error", h.tone_error);
    out.frame.layers.insert(out.frame.layers.begin(), std::move(h.layer));
    out.hatch_strokes = std::move(h.strokes);
  }

  add_counts(st, g, detected, visible, linked);
  out.segments = std::move(visible.segments);
  out.paths = std::move(linked.paths);
  return out;
}

}  // namespace inkline
