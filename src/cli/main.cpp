// inkline's command line: parse options, call the library, turn errors into one clear
// message and an exit code (2 bad input, 1 internal failure).
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/diff_command.h"
#include "cli/options.h"
#include "core/errors.h"
#include "core/temp_file.h"
#include "export/write_frame.h"
#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "scene/load_scene.h"
#include "stylize/scene_styles.h"

namespace fs = std::filesystem;
using namespace inkline;

namespace {

const char* const kDefaultScene = INKLINE_SOURCE_DIR "/samples/triceratops.xml";

// The scene to draw: a scene file, or a bare mesh (fitted, framed automatically), with the
// command-line options laid over it.
Scene make_scene(const RenderArgs& a) {
  Scene scene;
  if (is_scene_file(a.input)) {
    scene = load_scene(a.input);
  } else {
    scene.source = a.input;
    scene.meshes.push_back(fitted_mesh(a.input));
  }
  Camera& cam = scene.camera;
  if (a.eye || a.target || a.up) {
    if (!scene.camera_given) {  // a bare mesh: start from the default camera
      const Camera defaults;
      cam.eye = defaults.eye;
      cam.target = defaults.target;
      cam.up = defaults.up;
    }
    scene.camera_given = true;
  }
  if (a.eye) cam.eye = *a.eye;
  if (a.target) cam.target = *a.target;
  if (a.up) cam.up = *a.up;
  if (a.fov_deg) cam.fovy_deg = *a.fov_deg;
  if (a.width) cam.width = *a.width, cam.height = *a.height;
  if (glm::length(cam.eye - cam.target) == 0.0)
    throw InputError("options '--eye' and '--target': the eye is at the target");
  if (glm::length(glm::cross(cam.target - cam.eye, cam.up)) == 0.0)
    throw InputError("option '--up': parallel to the view direction (or zero)");
  if (a.fit)
    for (auto& m : scene.meshes) m.fit = true;
  if (a.lines) scene.lines.kinds = *a.lines;
  if (a.crease_angle_deg) scene.lines.crease_angle_deg = *a.crease_angle_deg;
  if (a.id_scale) scene.id_scale = *a.id_scale;
  if (!a.outputs.empty()) scene.output.patterns = a.outputs;
  if (scene.output.patterns.empty()) {
    const std::string stem = fs::path(scene.source).stem().string();
    for (const char* ext : {".svg", ".pdf", ".png"})
      scene.output.patterns.push_back("inkline-out/" + stem + ext);
  }
  for (const auto& p : scene.output.patterns) format_of(p);  // bad extensions fail early
  return scene;
}

// The frame options: the scene's settings, then the command line over them.
FrameOptions frame_options(const Scene& scene, const RenderArgs& args) {
  FrameOptions opt;
  opt.detect.kinds = scene.lines.kinds;
  opt.detect.crease_angle_deg = scene.lines.crease_angle_deg;
  opt.id_scale = scene.id_scale;
  opt.style = scene_style_options(scene);  // the scene's <style>s (docs/styles.md)
  if (!args.style.empty()) {  // --style: the preset for every mesh and kind
    opt.style.enabled = true;
    opt.style.styles = style_preset(args.style);
    opt.style.per_mesh.clear();
  }
  opt.style.clean_outlines = args.clean_outlines;
  opt.color_paths = args.color_paths;
  if (args.visibility == "exact") opt.visibility_mode = VisibilityMode::Exact;
  opt.link = scene.link;  // the scene's <link>, then the command line over it
  if (args.linking) parse_link_mode(args.linking->c_str(), opt.link.mode);
  if (args.link_angle_deg) opt.link.max_angle_deg = *args.link_angle_deg;
  if (args.link_gap_px) opt.link.max_gap_px = *args.link_gap_px;
  if (args.merge_angle_deg) opt.link.merge_angle_deg = *args.merge_angle_deg;
  if (args.smooth_px) opt.link.smooth_px = *args.smooth_px;
  if (args.absorb_px) opt.link.absorb_px = *args.absorb_px;
  opt.hatch.enabled = args.hatch || scene.hatch.enabled;  // the scene's <hatch>, then the flags
  if (scene.hatch.density) opt.hatch.density = *scene.hatch.density;
  if (scene.hatch.min_length_px) opt.hatch.min_length_px = *scene.hatch.min_length_px;
  if (scene.hatch.steps) opt.hatch.steps = *scene.hatch.steps;
  if (scene.hatch.tolerance) opt.hatch.tolerance = *scene.hatch.tolerance;
  if (scene.hatch.wiggle_px) opt.hatch.wiggle_px = *scene.hatch.wiggle_px;
  opt.hatch.light_dir = args.light ? *args.light : scene.light_dir;
  if (args.hatch_density) opt.hatch.density = *args.hatch_density;
  if (args.hatch_min_length_px) opt.hatch.min_length_px = *args.hatch_min_length_px;
  if (args.hatch_steps) opt.hatch.steps = *args.hatch_steps;
  if (args.hatch_tolerance) opt.hatch.tolerance = *args.hatch_tolerance;
  if (args.hatch_wiggle_px) opt.hatch.wiggle_px = *args.hatch_wiggle_px;
  return opt;
}

int render(const RenderArgs& args) {
  Timer total;
  const Scene scene = make_scene(args);
  const PreparedScene prepared = prepare_scene(scene);

  const FrameOptions opt = frame_options(scene, args);

  // OpenGL context, mesh uploads, shader compilation: once per scene, not per frame.
  Timer gl_setup;
  IdRenderer ids(prepared.geometry);
  std::unique_ptr<HatchRenderer> hatch;
  if (opt.hatch.enabled) hatch = std::make_unique<HatchRenderer>(prepared.geometry, opt.hatch.tone);
  const double gl_setup_ms = gl_setup.ms();
  FrameResult result = render_frame(prepared.geometry, ids, prepared.camera, opt, 1, hatch.get());

  Timer t;
  std::vector<std::string> written;
  for (const auto& pattern : scene.output.patterns) {
    const std::string path = expand_pattern(pattern, result.frame.number);
    write_frame(result.frame, path);
    written.push_back(path);
  }
  const double export_ms = t.ms();

  FrameStats stats;
  stats.frame = result.stats.frame;
  stats.add_ms("load", prepared.load_ms);
  stats.add_ms("gl_setup", gl_setup_ms);
  for (const auto& kv : result.stats.ms) stats.ms.push_back(kv);
  stats.add_ms("export", export_ms);
  stats.add_ms("total", total.ms());
  stats.counts = result.stats.counts;
  stats.add_count("faces_dropped.degenerate", double(prepared.degenerate_faces));
  stats.add_count("faces_dropped.non_manifold", double(prepared.non_manifold_faces));
  if (!args.stats_path.empty()) {
    write_text_file(args.stats_path, stats_json({stats}));
    written.push_back(args.stats_path);
  }
  if (!args.quiet)
    for (const auto& p : written) std::cout << p << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc > 1 && std::string(argv[1]) == "diff") return diff_command(argc - 1, argv + 1);
    if (argc > 1 && std::string(argv[1]) == "bench-accuracy")
      return bench_accuracy_command(argc - 1, argv + 1);
    CliCommand cmd = parse_command_line(argc, argv);
    switch (cmd.kind) {
      case CliCommand::Kind::Help: std::cout << kMainHelp; return 0;
      case CliCommand::Kind::RenderHelp: std::cout << kRenderHelp; return 0;
      case CliCommand::Kind::Version: std::cout << "inkline 0.1.0\n"; return 0;
      case CliCommand::Kind::Render: break;
    }
    if (cmd.render.input.empty()) {
      if (!fs::exists(kDefaultScene))
        throw InputError(kDefaultScene, "default sample scene not found");
      cmd.render.input = kDefaultScene;
    }
    return render(cmd.render);
  } catch (const InputError& e) {
    std::cerr << "inkline: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "inkline: internal error: " << e.what() << '\n';
    return 1;
  }
}
