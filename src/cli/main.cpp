// inkline's command line: parse options, call the library, turn errors into one clear
// message and an exit code (2 bad input, 1 internal failure).
#include <filesystem>
#include <iostream>

#include "cli/bench_accuracy.h"
#include "cli/diff_command.h"
#include "cli/options.h"
#include "core/errors.h"
#include "core/temp_file.h"
#include "export/write_frame.h"
#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "raster/scene_renderers.h"
#include "scene/load_scene.h"
#include "scene/resolve_styles.h"

namespace fs = std::filesystem;
using namespace inkline;

namespace {

const char* const kDefaultScene = INKLINE_SOURCE_DIR "/samples/triceratops.xml";

// The scene to draw: a scene file, or a bare mesh (fitted, framed automatically), with the
// command-line settings laid over it.
Scene make_scene(const RenderArgs& args) {
  Scene scene;
  if (is_scene_file(args.input)) {
    scene = load_scene(args.input);
  } else {
    scene.source = args.input;
    scene.meshes.push_back(fitted_mesh(args.input));
  }
  apply_settings(args, scene);
  for (const auto& p : scene.output.patterns()) format_of(p);  // bad extensions fail early
  return scene;
}

int render(const RenderArgs& args) {
  Timer total;
  const Scene scene = make_scene(args);
  const PreparedScene prepared = prepare_scene(scene);
  const FrameOptions opt = frame_options(scene);

  // OpenGL context, mesh uploads, shader compilation: once per scene, not per frame, and
  // only for what the scene draws with.
  Timer gl_setup;
  SceneRenderers renderers(prepared.geometry, opt);
  const double gl_setup_ms = gl_setup.ms();
  FrameResult result = render_frame(prepared.geometry, prepared.camera, opt, renderers, 1);

  Timer t;
  std::vector<std::string> written;
  for (const auto& pattern : scene.output.patterns()) {
    const std::string path = expand_pattern(pattern, result.frame.number);
    write_frame(result.frame, path);
    written.push_back(path);
  }
  const double export_ms = t.ms();

  FrameStats stats;
  stats.frame = result.stats.frame;
  stats.add_ms("load", prepared.load_ms);
  stats.add_ms("gl_setup", gl_setup_ms);
  stats.add_ms(result.stats.ms);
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
      case CliCommand::Kind::RenderHelp: std::cout << render_help(); return 0;
      case CliCommand::Kind::Settings: std::cout << settings_listing(cmd.markdown); return 0;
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
