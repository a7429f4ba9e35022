#include "cli/render_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/progress.h"
#include "core/errors.h"
#include "core/parallel.h"
#include "core/temp_file.h"
#include "core/tolerances.h"
#include "export/sequence_file.h"
#include "export/write_frame.h"
#include "pipeline/choose_setting.h"
#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "pipeline/run_frames.h"
#include "pipeline/sequence.h"
#include "pipeline/sheet.h"
#include "raster/gl_context.h"
#include "raster/scene_renderers.h"
#include "scene/load_scene.h"
#include "scene/parse_text.h"
#include "scene/resolve_page.h"
#include "scene/resolve_styles.h"

namespace fs = std::filesystem;

namespace inkline {
namespace {

bool has_frame_number(const std::string& pattern) { return pattern.find('#') != std::string::npos; }

// Where a sequence's frames go: a file per frame (patterns with #, and every pattern when
// one frame is rendered), and files that hold the whole sequence (a PDF of pages, an
// animated SVG).
struct Routes {
  std::vector<std::string> per_frame;
  std::vector<std::string> whole;
};

Routes route(const Scene& scene, int frames) {
  Routes r;
  for (const std::string& p : scene.output.patterns()) {
    if (has_frame_number(p) || frames == 1) {
      r.per_frame.push_back(p);
      continue;
    }
    const std::string many = std::to_string(frames) + " frames into one ";
    switch (format_of(p)) {
      case FileFormat::Pdf: r.whole.push_back(p); break;
      case FileFormat::Svg:
        if (!scene.output.animate)
          throw InputError(p, many + ".svg: add #### to the name (a file per frame) or --animate (one SVG that plays them)");
        r.whole.push_back(p);
        break;
      case FileFormat::Png: throw InputError(p, many + ".png: add #### to the name (a file per frame)");
    }
  }
  return r;
}

// The faces the loader dropped, by reason: part of every frame's counts.
void add_faces_dropped(FrameStats& s, const PreparedScene& prepared) {
  s.add_count("faces_dropped.degenerate", double(prepared.degenerate_faces));
  s.add_count("faces_dropped.non_manifold", double(prepared.non_manifold_faces));
  s.add_count("faces_dropped.bad_index", double(prepared.bad_index_faces));
  s.add_count("faces_dropped.too_few_corners", double(prepared.too_few_corners_faces));
  s.add_count("faces_dropped.repeated_vertex", double(prepared.repeated_vertex_faces));
}

// The frame's stats as --stats writes them: the stages', then export, the frame's total and
// the faces dropped.
FrameStats frame_stats(const FrameResult& r, const PreparedScene& prepared, double export_ms, double total_ms) {
  FrameStats s = r.stats;
  s.add_ms("export", export_ms);
  s.add_ms("total", total_ms);
  add_faces_dropped(s, prepared);
  return s;
}

// Counts for the first frame's stats (the --accuracy choice), appended after its own.
using ExtraCounts = std::vector<std::pair<std::string, double>>;

// What render_command made once for the scene before its frames.
struct SceneSetup {
  double gl_setup_ms = 0.0;  // making the renderers
  ExtraCounts extra;         // for the first frame's stats
  bool draw_ahead = false;   // a sequence's frames drawn on this thread, finished on a helper
};

int render_still(const RenderArgs& args, const Scene& scene, const PreparedScene& prepared,
                 const FrameOptions& opt, SceneRenderers& renderers, const SceneSetup& setup,
                 const Timer& total) {
  FrameResult result = prepared.sheet.empty()
                           ? render_frame(prepared.geometry, prepared.camera, opt, renderers, 1)
                           : render_sheet(prepared, opt, renderers, prepared.camera.width, prepared.camera.height);

  // Every file of the frame, and the stats, appear together or not at all.
  Timer t;
  OutputFiles files;
  for (const auto& pattern : scene.output.patterns()) {
    const std::string path = expand_pattern(pattern, result.frame.number);
    files.add(path, frame_file_bytes(result.frame, path));
  }
  const double export_ms = t.ms();

  FrameStats stats;
  stats.frame = result.stats.frame;
  stats.add_ms("load", prepared.load_ms);
  stats.add_ms("gl_setup", setup.gl_setup_ms);
  stats.add_ms(result.stats.ms);
  stats.add_ms("export", export_ms);
  stats.add_ms("total", total.ms());
  stats.counts = result.stats.counts;
  stats.counts.insert(stats.counts.end(), setup.extra.begin(), setup.extra.end());
  add_faces_dropped(stats, prepared);
  if (!args.stats_path.empty()) files.add(args.stats_path, stats_json({stats}));
  files.commit([&](const std::vector<std::string>& written) {
    if (!args.quiet)
      for (const auto& p : written) std::cout << p << '\n' << std::flush;
  });
  return 0;
}

int render_sequence(const RenderArgs& args, const Scene& scene, const PreparedScene& prepared,
                    const FrameOptions& opt, SceneRenderers& renderers, const SceneSetup& setup,
                    const Timer& total) {
  const SequencePlan plan = plan_sequence(scene);
  const int count = plan.frames.count();
  const Routes routes = route(scene, count);
  const bool progress_shown = !args.quiet && stderr_is_terminal();
  // Each path written is printed at once, and before a SIGTERM that came during its commit
  // takes effect (OutputFiles::commit): a scheduler's log of a killed task lists every frame
  // it wrote.
  std::vector<std::string> written;
  auto announce = [&](const std::vector<std::string>& paths) {
    for (const std::string& path : paths) {
      written.push_back(path);
      if (!args.quiet && !progress_shown) std::cout << path << '\n' << std::flush;
    }
  };

  // --resume: a frame is done when every file it goes to exists (written whole, so complete);
  // a file holding the whole sequence is never half there, so it needs every frame.
  const bool resume = scene.output.resume && routes.whole.empty();
  auto done_already = [&](int k) {
    if (!resume) return false;
    for (const std::string& p : routes.per_frame)
      if (!fs::exists(expand_pattern(p, k))) return false;
    return true;
  };

  SequenceStats seq;
  seq.load_ms = prepared.load_ms;
  seq.gl_setup_ms = setup.gl_setup_ms;
  Sequence sequence(scene, prepared, opt, plan);
  std::vector<std::unique_ptr<SequenceFile>> whole;
  for (const std::string& p : routes.whole)
    whole.push_back(std::make_unique<SequenceFile>(p, count, scene.animation.fps));

  // The frames rendered, in order: --warmup's, rendered unwritten for the state they hand on
  // (a frame that hands on nothing is not rendered: the frames after it do not depend on it),
  // then the frames asked for. --resume: a frame already written that hands state on
  // (particles' phases, hatch strokes, randomized detection's start) is rendered all the
  // same, unwritten, so that the frames after it are those of an uninterrupted run; one that
  // hands on nothing is skipped. The progress line counts the warm-up with the frames.
  struct Job {
    int frame;
    bool write;
  };
  // Carried hatching first renders --hatch-preroll frames before the timeline, the motion run
  // backwards, when the run starts at its first frame (or warms up from it): the strokes list
  // settles before anything is written, and every run that starts there alike.
  std::vector<Job> jobs;
  int warmup = carries_state(opt) ? plan.frames.first - plan.warmup_first : 0;
  if (carries_hatching(opt) && plan.warmup_first == plan.timeline.first) warmup += opt.hatch.preroll_frames;
  for (int k = plan.frames.first - warmup; k < plan.frames.first; ++k) jobs.push_back({k, false});
  Progress progress(warmup + count, progress_shown);
  for (int k = plan.frames.first; k <= plan.frames.last; ++k) {
    const bool done = done_already(k);
    if (!done || carries_state(opt)) jobs.push_back({k, !done});
    else progress.frame_done();
  }

  std::vector<FrameStats> stats;
  // Each frame rendered in ms: written (its files appear together or not at all), or only
  // counted when it is a warm-up or an already-written frame.
  Timer frames_timer;
  bool warmed_up = warmup == 0;
  auto complete = [&](const Job& job, const FrameResult& r, double render_ms) {
    if (!job.write) {
      if (job.frame < plan.frames.first) ++seq.warmup_frames;
      progress.frame_done();
      return;
    }
    if (!warmed_up) {
      seq.warmup_ms = frames_timer.ms();
      frames_timer.restart();
      warmed_up = true;
    }
    Timer write_timer;
    OutputFiles files;
    for (const std::string& p : routes.per_frame) {
      const std::string path = expand_pattern(p, job.frame);
      files.add(path, frame_file_bytes(r.frame, path));
    }
    files.commit(announce);
    for (auto& w : whole) w->add(r.frame);
    const double export_ms = write_timer.ms();
    seq.writing_ms += export_ms;
    ++seq.frames;
    stats.push_back(frame_stats(r, prepared, export_ms, render_ms + export_ms));
    if (stats.size() == 1) stats[0].counts.insert(stats[0].counts.end(), setup.extra.begin(), setup.extra.end());
    progress.frame_done();
  };
  // On two threads or more, each frame is finished on a helper thread while this one writes
  // the frame before and draws the next (run_frames); the files are those of one thread.
  std::vector<int> numbers;
  for (const Job& job : jobs) numbers.push_back(job.frame);
  seq.pipelined = run_frames(sequence, renderers, numbers, setup.draw_ahead,
                             [&](size_t i, const FrameResult& r, double ms) { complete(jobs[i], r, ms); });
  // The files of the whole sequence and the stats appear together or not at all.
  Timer finish_timer;
  for (auto& w : whole) w->finish();
  seq.writing_ms += finish_timer.ms();
  seq.frames_ms = frames_timer.ms();
  seq.total_ms = total.ms();
  OutputFiles last;
  for (auto& w : whole) last.add(w->finished_file());
  if (!args.stats_path.empty()) last.add(args.stats_path, stats_json(stats, &seq));
  last.commit(announce);
  if (progress_shown && !written.empty()) {  // the bar stood in for the list: sum it up
    std::cout << written.front();
    if (written.size() > 1) std::cout << " … " << written.back() << " (" << written.size() << " files)";
    std::cout << '\n';
  }
  return 0;
}

// The files a run may write, for removing the temporaries a killed run left beside them.
std::vector<std::string> targets_of(const Scene& scene, const RenderArgs& args) {
  std::vector<std::string> out;
  const bool sequence = is_sequence(scene);
  const FrameRange frames = sequence ? plan_sequence(scene).frames : FrameRange{1, 1};
  for (const std::string& p : scene.output.patterns()) {
    if (!has_frame_number(p)) out.push_back(p);
    else
      for (int k = frames.first; k <= frames.last; ++k) out.push_back(expand_pattern(p, k));
  }
  if (!args.stats_path.empty()) out.push_back(args.stats_path);
  return out;
}

// A scene file writes only below the current folder, unless --allow-outside; -o anywhere.
void check_scene_outputs(const Scene& scene, const RenderArgs& args) {
  if (!args.outputs.empty() || scene.output.allow_outside) return;
  for (const std::string& p : scene.output.patterns()) {
    const fs::path n = fs::path(p).lexically_normal();
    if (n.is_absolute() || n.empty() || *n.begin() == "..")
      throw InputError(scene.source, "output '" + p + "' lies outside the current folder: a scene file "
                                     "writes only below it (--allow-outside lets it; -o writes anywhere)");
  }
}

// The images the frames draw with OpenGL fit its largest image side (queried: 16384 px with
// Debian 12's OSMesa), checked before anything is drawn so that the message names the scene.
// A scene that needs no OpenGL renderer (exact visibility, no hatching) makes no context.
void check_image_sizes(const Scene& scene, const FrameOptions& opt) {
  if (opt.link.mode == LinkMode::Particles && opt.visibility_mode == VisibilityMode::Exact)
    throw InputError(scene.source, "'--linking particles' links the ID image's particles: it needs "
                                   "'--visibility id'");
  const RendererNeeds needs = renderer_needs(opt);
  if (!needs.id_image && !needs.shading) return;
  const int id_limit = needs.id_image ? max_id_image_side(needs.id_raster) : 0;
  const int limit = needs.shading ? shared_gl_context().max_size() : 0;
  const Camera& cam = scene.camera;
  const int id_w = std::max(1, int(std::lround(cam.width * opt.id_scale)));
  const int id_h = std::max(1, int(std::lround(cam.height * opt.id_scale)));
  const auto size = [](int w, int h) { return std::to_string(w) + "x" + std::to_string(h) + " px"; };
  if (needs.id_image && std::max(id_w, id_h) > id_limit)
    throw InputError(scene.source, "the ID image would be " + size(id_w, id_h) + " (id-scale " +
                                       format_number(opt.id_scale) + " × size " + size(cam.width, cam.height) +
                                       "), more than the " +
                                       (needs.id_raster == IdRaster::Cpu ? "CPU rasterizer's" : "OpenGL") +
                                       " limit of " + std::to_string(id_limit) +
                                       " px a side: lower the size or the id-scale");
  if (needs.shading && std::max(cam.width, cam.height) > limit)
    throw InputError(scene.source, "hatching draws tone images of the output size " + size(cam.width, cam.height) +
                                       ", more than the OpenGL limit of " + std::to_string(limit) + " px a side");
}

// --accuracy: the visibility setting for the scene, chosen on its first frame as loaded (a
// sequence keeps it for every frame), said on stderr and in the first frame's stats.
// renderers must have an ID rasterizer unless the request is below tol::kAccuracyExactBelowPx.
void choose_visibility(const RenderArgs& args, const Scene& scene, const PreparedScene& prepared,
                       SceneRenderers& renderers, FrameOptions& opt, ExtraCounts& counts) {
  Timer t;
  const double px = scene.accuracy_px;
  const int max_side = renderers.has_ids() ? max_id_image_side(opt.visibility.id_raster) : 0;
  const SettingChoice c = choose_setting(prepared.geometry, prepared.camera, opt, px, renderers, max_side);
  opt.visibility_mode = c.mode;
  if (c.mode == VisibilityMode::IdImage) opt.id_scale = c.id_scale;
  if (!args.quiet) std::cerr << "inkline: --accuracy " << format_number(px) << ": " << c.reason << '\n';
  counts.emplace_back("accuracy.requested_px", px);
  counts.emplace_back("accuracy.exact", c.mode == VisibilityMode::Exact ? 1.0 : 0.0);
  counts.emplace_back("accuracy.id_scale", c.mode == VisibilityMode::Exact ? 0.0 : c.id_scale);
  counts.emplace_back("accuracy.sample_tiles", double(c.sample_tiles));
  counts.emplace_back("accuracy.sample_features", double(c.sample_features));
  counts.emplace_back("accuracy.features", double(c.features));
  counts.emplace_back("accuracy.sample_length_px", c.sample_length_px);
  for (size_t i = 0; i < c.probes.size(); ++i) {
    const SettingProbe& p = c.probes[i];
    const std::string key = "accuracy.candidates." + std::to_string(i + 1) + ".";
    counts.emplace_back(key + "id_scale", p.id_scale);
    counts.emplace_back(key + "cost_model_ms", p.cost_estimate_ms);
    if (!p.probed) continue;
    counts.emplace_back(key + "precision", p.precision);
    counts.emplace_back(key + "recall", p.recall);
  }
  counts.emplace_back("accuracy.choice_ms", t.ms());
}

}  // namespace

Scene make_scene(const RenderArgs& args) {
  Scene scene;
  if (is_scene_file(args.input)) {
    scene = load_scene(args.input);
  } else {
    scene.source = args.input;
    scene.meshes.push_back(fitted_mesh(args.input));
  }
  apply_settings(args, scene);
  resolve_page(scene);
  for (const auto& p : scene.output.patterns()) format_of(p);  // bad extensions fail early
  if (is_sequence(scene)) route(scene, plan_sequence(scene).frames.count());  // and bad routes
  if (scene.sheet && is_sequence(scene))
    throw InputError(scene.source, "'--sheet' draws one still page of views: it cannot be animated");
  return scene;
}

int render_command(const RenderArgs& args) {
  Timer total;
  set_thread_count(args.threads);
  const Scene scene = make_scene(args);
  check_scene_outputs(scene, args);
  remove_stale_temporaries(targets_of(scene, args));
  FrameOptions opt = frame_options(scene);
  opt.hatch.measure_tone_error = !args.stats_path.empty();  // a --stats figure only
  if (scene.accuracy_px > 0.0 && opt.link.mode == LinkMode::Particles)
    throw InputError(scene.source, "'--accuracy' chooses the visibility, and '--linking particles' needs "
                                   "'--visibility id': give one of them");
  // A sequence on two threads or more is drawn on this one and finished on a helper
  // (render_sequence), which keeps both cores busy: OpenGL then draws on this thread alone.
  SceneSetup setup;
  setup.draw_ahead = is_sequence(scene) && thread_count() > 1 && draws_ahead(opt);
  if (setup.draw_ahead) draw_gl_on_calling_thread();
  check_image_sizes(scene, opt);
  const PreparedScene prepared = prepare_scene(scene);
  for (const std::string& w : prepared.warnings) std::cerr << "inkline: warning: " << w << '\n';

  // OpenGL context, mesh uploads, shader compilation: once per scene, not per frame, and only
  // for what the scene draws with (and for the ID images --accuracy probes with, which are
  // then the frames' too).
  RendererNeeds needs = renderer_needs(opt);
  if (scene.accuracy_px > 0.0) needs.id_image = scene.accuracy_px >= tol::kAccuracyExactBelowPx;
  Timer gl_setup;
  SceneRenderers renderers(prepared.geometry, needs);
  setup.gl_setup_ms = gl_setup.ms();
  if (scene.accuracy_px > 0.0) choose_visibility(args, scene, prepared, renderers, opt, setup.extra);
  if (is_sequence(scene)) return render_sequence(args, scene, prepared, opt, renderers, setup, total);
  return render_still(args, scene, prepared, opt, renderers, setup, total);
}

}  // namespace inkline
