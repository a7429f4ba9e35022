#pragma once
// The command line: what to do, and the settings that override the scene. Every flag that
// sets a scene setting comes from the settings table (scene/settings.h); the command line
// adds only the input, the output files, --stats, --quiet and --threads.
#include <string>
#include <utility>
#include <vector>

#include "scene/scene.h"
#include "scene/settings.h"

namespace inkline {

struct RenderArgs {
  std::string input;  // scene file or mesh file; empty = the default sample scene
  /// The settings given, in order, each with its value's text ("true" for a switch),
  /// already checked; applied over the scene by apply_settings().
  std::vector<std::pair<const Setting<Scene>*, std::string>> settings;
  std::vector<std::string> outputs;  // -o patterns; replace the scene's when given
  std::string stats_path;            // --stats FILE.json
  bool quiet = false;                // -q: do not print the paths written
  int threads = 0;                   // --threads N: the stages' threads (0 = one per core)
};

struct CliCommand {
  enum class Kind { Render, Help, RenderHelp, Settings, Version } kind = Kind::Render;
  RenderArgs render;
  bool markdown = false;  // inkline settings --markdown
};

/// A whole string as a finite number; throws InputError("option 'OPT': …") otherwise.
double parse_number(const std::string& opt, const std::string& text);

/// Parses argv. Throws InputError("option '--fov': …") for unknown options or bad values.
CliCommand parse_command_line(int argc, char** argv);

/// Lays the command line's settings over the scene, in the order given, then checks what
/// they must agree on (eye and target, up, the ID image size) and sets the outputs: -o
/// replaces the scene's, and a scene with none writes inkline-out/NAME.svg, .pdf and .png.
/// Throws InputError naming the options.
void apply_settings(const RenderArgs& args, Scene& scene);

extern const char* const kMainHelp;
/// `inkline render --help`: made from the settings table.
std::string render_help();
/// `inkline settings`: every setting, its spellings and its default; with markdown, the
/// attribute tables of docs/scene-format.md and docs/styles.md, one per element.
std::string settings_listing(bool markdown);

}  // namespace inkline
