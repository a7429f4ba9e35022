#include "pipeline/render_frame.h"

#include <algorithm>

#include "core/math.h"
#include "core/tolerances.h"
#include "hatch/hatch_frame.h"
#include "link/make_paths.h"
#include "link/path_stats.h"
#include "particles/particle_paths.h"
#include "pipeline/hidden_layer.h"
#include "plot/plot_frame.h"
#include "silhouette/detect_edges.h"
#include "stylize/style_frame.h"
#include "stylize/stylize_paths.h"
#include "visibility/exact_visibility.h"
#include "visibility/visible_segments.h"

namespace inkline {
namespace {

// Visible segments of the feature edges: from the ID reference image (the paper's method;
// the image is kept for linking's neighbourhood search), or exactly in object space.
VisibleSegments find_visible(const MeshGeometry& g, const Camera& cam, const DetectedEdges& detected,
                             const FrameOptions& opt, const IdImage& id_image, FrameStats& st) {
  Timer t;
  if (opt.visibility_mode == VisibilityMode::Exact) {
    VisibleSegments v;
    ExactVisibilityStats xs;
    v.segments = exact_visibility(g, cam, detected.features, opt.exact, &xs);
    st.add_ms("visibility", t.ms());
    st.add_count("exact.occluders", double(xs.occluders));
    st.add_count("exact.candidate_tests", double(xs.candidate_tests));
    return v;
  }
  VisibleSegments v = visible_segments(id_image, g, cam, detected.features, opt.visibility);
  st.add_ms("visibility", t.ms());
  return v;
}

// The period of the pattern each mesh and kind is drawn with.
PeriodOf period_of(const StyleOptions& style) {
  return [&style](uint32_t mesh, EdgeKind kind) { return style.style_for(mesh, kind).pattern_period_px(); };
}

// Half the part drawn at the pattern's own pace around each of its centres.
PeriodOf centre_half_of(const StyleOptions& style) {
  return [&style](uint32_t mesh, EdgeKind kind) { return style.style_for(mesh, kind).pattern_centre_half_px(); };
}

void add_particle_counts(FrameStats& st, const ParticlePaths& pp) {
  const double n = double(pp.particles);
  st.add_count("particles.count", n);
  st.add_count("particles.phase_from_previous", n > 0 ? double(pp.carried + pp.propagated) / n : 0.0);
  st.add_count("particles.carried", double(pp.carried));
  st.add_count("particles.propagated", double(pp.propagated));
  st.add_count("particles.phase_change_px", pp.phase_change_px);
  st.add_count("particles.period_px.mean", pp.period_mean_px);
  st.add_count("particles.period_px.spread", pp.period_spread_px);
  st.add_count("particles.short_dropped", double(pp.short_dropped));
  st.add_count("particles.short_length_px", pp.short_length_px);
  st.add_count("particles.claimed", double(pp.claimed));
  st.add_count("particles.cut_paths", double(pp.cut_paths));
  st.add_count("particles.centres", double(pp.centres));
  st.add_count("particles.centres_held", pp.centres > 0 ? double(pp.centres_carried) / double(pp.centres) : 0.0);
  st.add_count("particles.centres_carried", double(pp.centres_carried));
  st.add_count("particles.centres_inserted", double(pp.centres_inserted));
  st.add_count("particles.centres_joined", double(pp.centres_joined));
  st.add_count("particles.centres_cut_paths", double(pp.centres_cut_paths));
  st.add_count("particles.links_fast", double(pp.fast_links));
  st.add_count("particles.links_weighted", double(pp.weighted_links));
}

void add_hatch_counts(FrameStats& st, const HatchFrame& h) {
  const CarryCounts& c = h.carry;
  st.add_count("hatch.carried", double(c.kept));
  st.add_count("hatch.new", double(h.new_strokes));
  st.add_count("hatch.dropped.total", double(c.dropped()));
  st.add_count("hatch.dropped.off_surface", double(c.off_surface));
  st.add_count("hatch.dropped.hidden", double(c.hidden));
  st.add_count("hatch.dropped.lifetime", double(c.lifetime));
  st.add_count("hatch.dropped.crowded", double(c.crowded));
  st.add_count("hatch.dropped.tone", double(c.tone));
  st.add_count("hatch.dropped.overdraw", double(c.overdraw));
  st.add_count("hatch.dropped.length", double(c.length));
  // How far the surface moved the strokes it carried, against the radius of the carried-share
  // measure (docs/accuracy.md, "Where the 1.5 px measure stops"): the share of the moved
  // strokes within it, and the share of the frame's strokes placed again within it (the first
  // c.kept of the list), which the measure can reach if each stroke's ends move as its centre.
  auto within = [](double d) { return d < tol::kHatchCarriedMeasurePx; };
  const size_t kept_within =
      size_t(std::count_if(h.strokes.begin(), h.strokes.begin() + long(std::min(c.kept, h.strokes.size())),
                           [&](const HatchStroke& s) { return within(s.moved_px); }));
  st.add_count("hatch.moved_px.median", median(h.moved_px));
  st.add_count("hatch.moved_within_measure",
               h.moved_px.empty() ? 0.0 : double(std::count_if(h.moved_px.begin(), h.moved_px.end(), within)) / double(h.moved_px.size()));
  st.add_count("hatch.carried_share_bound", h.strokes.empty() ? 0.0 : double(kept_within) / double(h.strokes.size()));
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

// The image put where it lies on the paper (--page, --scale): every stroke moved by the
// image's offset, the paper's size given.
void place_on_paper(Frame& frame, const PageOptions& page) {
  frame.paper_width_mm = page.paper_width_mm;
  frame.paper_height_mm = page.paper_height_mm;
  frame.paper_in_inches = page.inches;
  if (page.offset_px != glm::dvec2(0.0)) frame.translate(page.offset_px);
}

// Whether periodic strokes carry their phase from frame to frame (in a sequence).
bool carries_phase(const FrameOptions& opt) { return opt.particles.coherence && opt.style.any_periodic(); }

}  // namespace

bool carries_hatching(const FrameOptions& opt) { return opt.hatch.enabled && opt.particles.coherence; }

bool uses_particles(const FrameOptions& opt, const FrameState& state) {
  return state.sequence && carries_phase(opt);
}

void plot_in_place(Frame& frame, const PlotOptions& opt, FrameStats& st) {
  Timer t;
  PlotFrame plotted = plot_frame(frame, opt);
  st.add_ms(plotted.ms);
  st.add_ms("plot", t.ms());
  for (const auto& [key, v] : plot_count_list(plotted.counts)) st.add_count("plot." + key, v);
  frame = std::move(plotted.frame);
}

bool carries_state(const FrameOptions& opt) {
  return carries_phase(opt) || carries_hatching(opt) || opt.detect.method == DetectMethod::Random;
}

FrameImages draw_frame_images(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt,
                              SceneRenderers& renderers, int frame_number, const FrameState& state) {
  FrameImages out;
  FrameStats& st = out.stats;
  Timer t;
  out.detected = detect_edges(g, cam, opt.detect, state.silhouette_edges, detect_seed(frame_number));
  st.add_ms("detect", t.ms());
  if (opt.detect.method == DetectMethod::Random) {  // what it found of the brute force's silhouette
    t.restart();
    DetectOptions brute = opt.detect;
    brute.method = DetectMethod::Brute;
    const double all = image_length_px(g, cam, detect_edges(g, cam, brute).silhouette_edges);
    const double found = image_length_px(g, cam, out.detected.silhouette_edges);
    st.add_ms("detect_check", t.ms());
    st.add_count("detect.edges_tested", double(out.detected.edges_tested));
    st.add_count("detect.found_share", all > 0.0 ? found / all : 1.0);
  }
  if (opt.visibility_mode == VisibilityMode::IdImage) {
    t.restart();
    out.id_image = renderers.ids().render(cam, out.detected.features, opt.id_scale);
    st.add_ms("id_image", t.ms());
  }
  if (opt.hatch.enabled)  // a carried strokes list is anchored to the faces of the direction image
    out.hatch = hatch_images(renderers, cam, opt.light_dir, state.sequence && carries_hatching(opt));
  return out;
}

FrameResult render_frame(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt,
                         SceneRenderers& renderers, int frame_number, const FrameState& state) {
  return finish_frame(g, cam, opt, draw_frame_images(g, cam, opt, renderers, frame_number, state), frame_number,
                      state);
}

FrameResult finish_frame(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt, FrameImages images,
                         int frame_number, const FrameState& state) {
  FrameResult out;
  out.stats = std::move(images.stats);
  FrameStats& st = out.stats;
  st.frame = frame_number;
  out.frame.number = frame_number;
  out.frame.width = cam.width;
  out.frame.height = cam.height;
  out.frame.mm_per_px = opt.mm_per_px;
  const DetectedEdges& detected = images.detected;
  const IdImage& id_image = images.id_image;
  VisibleSegments visible = find_visible(g, cam, detected, opt, id_image, st);

  Timer t;  // overlap correction + linking (or the naive chaining)
  const bool has_ids = opt.visibility_mode == VisibilityMode::IdImage;
  out.state = state;
  out.state.silhouette_edges = detected.silhouette_edges;
  LinkedPaths linked;
  const bool particle_strokes = has_ids && opt.link.mode == LinkMode::Particles;
  const bool coherent = uses_particles(opt, state);
  if (!particle_strokes)
    linked = make_paths(visible.segments, g, has_ids ? &id_image : nullptr, detected.features, opt.link);
  out.state.particles = {};
  if (particle_strokes || coherent) {  // Bourdev §6: particles, phases
    ParticlePaths pp = particle_paths(has_ids ? &id_image : nullptr, visible.segments, g, cam,
                                      detected.features, period_of(opt.style), centre_half_of(opt.style),
                                      coherent ? state.particles : ParticleState{}, opt.particles,
                                      particle_strokes ? nullptr : &linked.paths);
    st.add_ms(pp.ms);
    add_particle_counts(st, pp);
    if (particle_strokes) linked.paths = std::move(pp.paths);
    if (coherent) out.state.particles = std::move(pp.state);
  }
  st.add_ms("link", t.ms());

  t.restart();  // the lines layer: plain pen strokes, or the chosen styles (hybrid §6)
  Layer lines = make_layer(LayerKind::Lines, "lines");
  lines.edges = opt.detect.kinds;
  if (opt.style.enabled) {
    const StyleFrame cues = style_frame(g, cam);
    if (!out.state.first_cues) out.state.first_cues = cues;  // a first frame is its own reference
    lines.strokes = stylize_paths(linked.paths, cues, *out.state.first_cues, styles_in_px(opt.style, opt.mm_per_px));
    st.add_ms("stylize", t.ms());
  } else {
    lines.strokes = path_strokes(linked.paths, opt.line_width_px, opt.link.smooth_px);
    if (opt.color_paths)
      for (size_t i = 0; i < lines.strokes.size(); ++i) lines.strokes[i].color = path_colour(i);
    st.add_ms("smooth", t.ms());
  }
  out.frame.add_layer(std::move(lines));
  const uint32_t meshes = g.face_mesh.empty() ? 1u : g.face_mesh.back() + 1;
  if (opt.detect.hidden)  // the occluded parts, dashed, under the visible lines: a layer per mesh
    for (Layer& l : split_meshes(hidden_layer(g, cam, opt, detected, visible.segments, has_ids ? &id_image : nullptr,
                                              linked.paths, st),
                                 "hidden", meshes))
      out.frame.add_layer(std::move(l));

  if (opt.hatch.enabled) {  // hatching (pen-and-ink §3): under the lines, stopping at them
    t.restart();
    const bool coherent = state.sequence && carries_hatching(opt);  // §4: the strokes list carried
    double images_ms = 0.0;  // drawn before, by draw_frame_images
    for (const auto& [stage, ms] : images.hatch->ms) images_ms += ms;
    HatchFrame h = hatch_frame(std::move(*images.hatch), g, cam, out.frame.strokes(LayerKind::Lines), opt.hatch,
                               coherent ? &state.hatch : nullptr);
    st.add_ms(h.ms);
    st.add_ms("hatch", images_ms + t.ms());
    st.add_count("hatch_strokes", double(h.strokes.size()));
    if (h.tone_error) st.add_count("tone_error", *h.tone_error);
    if (coherent) add_hatch_counts(st, h);
    out.frame.add_layer(std::move(h.layer));
    if (coherent) out.state.hatch = std::move(h.strokes);
  }

  // The lines as layered: one layer per mesh and kind (docs/design.md, "Layers").
  std::vector<Layer>& layers = out.frame.layers;
  const auto whole = std::find_if(layers.begin(), layers.end(), [](const Layer& l) { return l.kind == LayerKind::Lines; });
  const Layer lines_whole = std::move(*whole);
  layers.erase(whole);
  for (Layer& l : split_lines(lines_whole, meshes)) out.frame.add_layer(std::move(l));

  out.frame.title = opt.page.title;
  out.frame.description = opt.page.description;
  if (opt.page.on_paper) place_on_paper(out.frame, opt.page);

  add_counts(st, g, detected, visible, linked);
  if (opt.plot.enabled) plot_in_place(out.frame, opt.plot, st);
  out.segments = std::move(visible.segments);
  out.paths = std::move(linked.paths);
  return out;
}

}  // namespace inkline
