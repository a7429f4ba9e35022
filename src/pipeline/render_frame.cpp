#include "pipeline/render_frame.h"

namespace inkline {
namespace {

// For now each visible segment is its own stroke (linking comes in src/link/).
Layer segment_strokes(const std::vector<Segment>& segments, double width) {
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
                         const FrameOptions& opt, int frame_number) {
  FrameResult out;
  FrameStats& st = out.stats;
  st.frame = frame_number;
  Timer t;

  const DetectedEdges detected = detect_edges(g, cam, opt.detect);
  st.add_ms("detect", t.ms());

  t.restart();
  const IdImage id_image = ids.render(cam, g, detected.features, opt.id_scale);
  st.add_ms("id_image", t.ms());

  t.restart();
  VisibleSegments visible = visible_segments(id_image, g, cam, detected.features, opt.visibility);
  st.add_ms("visibility", t.ms());

  out.frame.number = frame_number;
  out.frame.width = cam.width;
  out.frame.height = cam.height;
  out.frame.layers.push_back(segment_strokes(visible.segments, opt.line_width_px));

  st.add_count("faces", double(g.n_faces()));
  st.add_count("edges", double(g.n_edges()));
  st.add_count("silhouette_edges", double(detected.silhouette));
  st.add_count("border_edges", double(detected.border));
  st.add_count("crease_edges", double(detected.crease));
  st.add_count("edges_in_L", double(visible.edges_in_L));
  st.add_count("segments", double(visible.segments.size()));
  out.segments = std::move(visible.segments);
  return out;
}

}  // namespace inkline
