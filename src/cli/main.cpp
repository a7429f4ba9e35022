// inkline's command line: parse options, call the library, turn errors into one clear
// message and an exit code: 2 for bad input, 3 for an internal failure (a bug, or memory
// running out), 1 only for `inkline diff`'s "the drawings differ".
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "cli/bench_accuracy.h"
#include "cli/diff_command.h"
#include "cli/options.h"
#include "cli/plan_command.h"
#include "cli/render_command.h"
#include "core/errors.h"

namespace fs = std::filesystem;
using namespace inkline;

namespace {

const char* const kDefaultScene = INKLINE_SOURCE_DIR "/samples/triceratops.xml";

CliCommand parse(std::vector<std::string> args) {
  args.insert(args.begin(), "inkline");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return parse_command_line(int(argv.size()), argv.data());
}

// `inkline` alone: the default scene as its own outputs say (SVG, PDF, PNG), then hatched
// with the ink style, then as a 48-frame turntable in one SVG that plays in a browser.
int first_run() {
  if (!fs::exists(kDefaultScene)) throw InputError(kDefaultScene, "default sample scene not found");
  const std::string scene = kDefaultScene;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"render", scene},
        std::vector<std::string>{"render", scene, "--style", "ink", "--hatch", "-o",
                                 "inkline-out/triceratops-ink-hatched.svg", "-o",
                                 "inkline-out/triceratops-ink-hatched.png"},
        std::vector<std::string>{"render", scene, "--frames", "1-48", "--turntable", "360",
                                 "--animate", "-q", "-o", "inkline-out/triceratops-turntable.svg"}}) {
    const int code = render_command(parse(args).render);
    if (code != 0) return code;
  }
  std::cout << "inkline-out/triceratops-turntable.svg (48 frames: open it in a browser)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 1) return first_run();
    if (std::string(argv[1]) == "diff") return diff_command(argc - 1, argv + 1);
    if (std::string(argv[1]) == "plan") return plan_command(argc - 1, argv + 1);
    if (std::string(argv[1]) == "bench-accuracy") return bench_accuracy_command(argc - 1, argv + 1);
    const CliCommand cmd = parse_command_line(argc, argv);
    switch (cmd.kind) {
      case CliCommand::Kind::Help: std::cout << kMainHelp; return 0;
      case CliCommand::Kind::RenderHelp: std::cout << render_help(); return 0;
      case CliCommand::Kind::Settings: std::cout << settings_listing(cmd.markdown); return 0;
      case CliCommand::Kind::Version: std::cout << "inkline 0.1.0\n"; return 0;
      case CliCommand::Kind::Render: return render_command(cmd.render);
    }
    return 0;
  } catch (const InputError& e) {
    std::cerr << "inkline: " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "inkline: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "inkline: internal error (a bug in inkline; please report it): " << e.what() << '\n';
    return 3;
  }
}
