#include "cli/options.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/errors.h"
#include "core/limits.h"
#include "scene/parse_text.h"

namespace inkline {

const char* const kMainHelp = R"(inkline: vector line illustrations of 3D triangle meshes

Usage:
  inkline                      render the default sample scene into ./inkline-out/
  inkline render INPUT [options]
                               render a scene file (.xml) or a mesh (.off .obj .ply .stl)
  inkline render --help        the render options
  inkline settings [--markdown]
                               every setting: flag, scene attribute, default, range
  inkline diff A.svg B.svg [--tol PX] [--min R] [--scale-b F] [--layer NAME] [--json]
                               compare two drawings (exit 0 same, 1 different)
  inkline plan INPUT [options] --chunks N [--warmup K] [--slurm FILE]
                               an animation split into chunks of frames: one render
                               command per chunk (GNU parallel), or a Slurm array job
  inkline bench-accuracy [...] the speed / accuracy table of docs/accuracy.md
  inkline --help | --version

Documentation: docs/pipeline.md, docs/scene-format.md. Exit codes: 0 success,
1 the drawings differ (diff), 2 bad input or options, 3 internal failure (a bug) or out of memory.
)";

namespace {

constexpr int kHelpColumn = 22;  // where the flag descriptions of --help start
constexpr int kHelpWidth = 92;   // the widest --help line

[[noreturn]] void bad(const std::string& opt, const std::string& what) {
  throw InputError("option " + quote(opt) + ": " + what);
}

Complain complain_about(const std::string& flag) {
  return [flag](const std::string& what) { bad(flag, what); };
}

// What --help shows of a flag's value: its choices when there are few, else a placeholder.
std::string placeholder(const Setting<Scene>& s) {
  if (s.type == SettingType::Choice) {
    std::string words;
    for (const std::string& c : s.choices) words += (words.empty() ? "" : "|") + c;
    return words;
  }
  return value_placeholder(s.type, s.unit);
}

// text wrapped to kHelpWidth, continuation lines indented to kHelpColumn.
std::string wrap(const std::string& first, const std::string& text) {
  std::string out = first;
  if (int(out.size()) < kHelpColumn) out.append(size_t(kHelpColumn - int(out.size())), ' ');
  else out += "\n" + std::string(kHelpColumn, ' ');
  int column = kHelpColumn;
  bool line_start = true;
  size_t i = 0;
  while (i < text.size()) {
    const size_t sp = text.find(' ', i);
    const std::string word = text.substr(i, sp == std::string::npos ? std::string::npos : sp - i);
    i = sp == std::string::npos ? text.size() : sp + 1;
    if (!line_start && column + 1 + int(word.size()) > kHelpWidth) {
      out += "\n" + std::string(kHelpColumn, ' ');
      column = kHelpColumn;
      line_start = true;
    }
    if (!line_start) out += ' ', ++column;
    out += word;
    column += int(word.size());
    line_start = false;
  }
  return out + "\n";
}

std::string help_line(const Setting<Scene>& s) {
  const Scene defaults;
  std::string text = s.help + (s.unit.empty() || s.type == SettingType::Choice ? "" : " [" + s.unit + "]");
  std::string notes;
  const std::string d = s.show(defaults);
  if (s.type != SettingType::Bool && !d.empty()) notes = "default " + d;
  if ((s.type == SettingType::Number || s.type == SettingType::Whole) && !s.range.interval().empty())
    notes += (notes.empty() ? "" : ", ") + std::string("in ") + s.range.interval();
  if (!notes.empty()) text += " (" + notes + ")";
  const std::string value = placeholder(s);
  return wrap("  " + s.flag + (value.empty() ? "" : " " + value), text);
}

}  // namespace

double parse_number(const std::string& opt, const std::string& text) {
  const std::optional<double> v = parse_double(text);
  if (!v) bad(opt, quote(text) + " is not a finite number");
  return *v;
}

std::string render_help() {
  std::string out = R"(Usage: inkline render INPUT [options]

INPUT is a scene file (.xml, docs/scene-format.md) or a mesh file (.off .obj .ply .stl).
For a bare mesh, --fit is on and the camera frames the whole fitted mesh from the
direction (2.5, -2.5, 1.8), z up, fov 35 (unless --eye, --target or --up is given).
Each option overrides the scene file's setting of the same name (inkline settings).
)";
  for (const std::string& g : help_groups()) {
    out += "\n" + g + ":\n";
    for (const Setting<Scene>& s : scene_settings())
      if (!s.flag.empty() && s.group == g) out += help_line(s);
  }  // the last group, Output, goes on with the command line's own:
  out += wrap("  -o PATTERN",
              "output file; the format from the extension (.svg .pdf .png); #### is the "
              "zero-padded frame number; repeatable (default: the scene's outputs, or "
              "inkline-out/NAME.svg, .pdf and .png)");
  out += wrap("  --stats FILE.json", "per-frame milliseconds of each stage and counts");
  out += wrap("  -q, --quiet", "do not print the paths written");
  out += wrap("  --threads N", "threads the stages may use (default 0: one per core; from 2, a "
              "sequence finishes each frame on a second thread while it draws the next); the output "
              "is the same for any N");
  return out;
}

std::string settings_listing(bool markdown) {
  if (markdown) {
    std::string out;
    for (const std::string& e : documented_elements())
      out += "<!-- settings:" + e + " -->\n" + markdown_table(element_rows(e)) + "<!-- /settings -->\n";
    return out;
  }
  const Scene defaults;
  std::string out = "setting                   flag                  default        type\n";
  auto pad = [](std::string s, size_t n) { return s.size() < n ? s + std::string(n - s.size(), ' ') : s + " "; };
  for (const Setting<Scene>& s : scene_settings()) {
    if (s.custom) continue;
    out += pad(s.element.empty() ? "(command line)" : s.element + "." + s.attribute, 26) +
           pad(s.flag.empty() ? "-" : s.flag, 22) + pad(s.show(defaults).empty() ? "-" : s.show(defaults), 15) +
           (s.element.empty() && s.type == SettingType::Bool ? "switch" : type_text(s.type, s.range, s.choices)) +
           (s.unit.empty() ? "" : " [" + s.unit + "]") + "\n";
  }
  out += "\nPer mesh (<mesh>), per line choice (<lines>, <mesh>) and per <style>: "
         "inkline settings --markdown, docs/scene-format.md, docs/styles.md.\n";
  return out;
}

CliCommand parse_command_line(int argc, char** argv) {
  CliCommand cmd;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return cmd;  // the default sample scene
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    cmd.kind = CliCommand::Kind::Help;
    return cmd;
  }
  if (args[0] == "--version") {
    cmd.kind = CliCommand::Kind::Version;
    return cmd;
  }
  if (args[0] == "settings") {
    cmd.kind = CliCommand::Kind::Settings;
    for (size_t i = 1; i < args.size(); ++i) {
      if (args[i] == "--markdown") cmd.markdown = true;
      else throw InputError("unknown option '" + args[i] + "' (inkline settings [--markdown])");
    }
    return cmd;
  }
  if (args[0] != "render") throw InputError("unknown command '" + args[0] + "' (see inkline --help)");

  RenderArgs& r = cmd.render;
  Scene scratch;  // each value is checked as it is read, before any file is
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) bad(a, "needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      cmd.kind = CliCommand::Kind::RenderHelp;
      return cmd;
    } else if (a == "-o" || a == "--output") {
      r.outputs.push_back(value());
    } else if (a == "--stats") {
      r.stats_path = value();
    } else if (a == "-q" || a == "--quiet") {
      r.quiet = true;
    } else if (a == "--threads") {
      const double n = parse_number(a, value());
      if (n != std::floor(n) || n < 0 || n > limits::kMaxThreads)
        bad(a, "must be a whole number from 0 (one per core) to " + std::to_string(limits::kMaxThreads));
      r.threads = int(n);
    } else if (const Setting<Scene>* s = find_flag(a)) {
      const std::string v = s->type == SettingType::Bool ? "true" : value();
      s->set(scratch, v, complain_about(a));
      r.settings.emplace_back(s, v);
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option " + quote(a) + " (see inkline render --help)");
    } else if (r.input.empty()) {
      r.input = a;
    } else {
      throw InputError("unexpected argument " + quote(a) + ": only one INPUT is taken");
    }
  }
  if (r.input.empty()) throw InputError("inkline render: missing INPUT (a scene or mesh file)");
  return cmd;
}

void apply_settings(const RenderArgs& args, Scene& scene) {
  for (const auto& [s, v] : args.settings) s->set(scene, v, complain_about(s->flag));
  // The scene file's camera was checked as it was read: a problem now comes from the options.
  if (const std::string problem = camera_problem(scene.camera); !problem.empty()) {
    std::string flags;
    for (const auto& [s, v] : args.settings)
      if (s->element == "camera" && flags.find("'" + s->flag + "'") == std::string::npos)
        flags += (flags.empty() ? "'" : ", '") + s->flag + "'";
    if (flags.empty()) throw InputError(scene.source, "<camera>: " + problem);
    throw InputError("camera option " + flags + ": " + problem);
  }
  if (!args.outputs.empty()) {
    scene.output.name.clear();
    scene.output.files = args.outputs;
  }
  if (scene.output.patterns().empty()) {
    scene.output.name = "inkline-out/" + std::filesystem::path(scene.source).stem().string();
    scene.output.formats = {"svg", "pdf", "png"};
  }
}

}  // namespace inkline
