#include "cli/options.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/errors.h"

namespace inkline {

const char* const kMainHelp = R"(inkline: vector line illustrations of 3D triangle meshes

Usage:
  inkline                      render the default sample scene into ./inkline-out/
  inkline render INPUT [options]
                               render a scene file (.xml) or a mesh (.off .obj .ply .stl)
  inkline render --help        the render options
  inkline --help | --version

Documentation: docs/pipeline.md, docs/scene-format.md. Exit codes: 0 success,
2 bad input or options, 1 internal failure.
)";

const char* const kRenderHelp = R"(Usage: inkline render INPUT [options]

INPUT is a scene file (.xml, docs/scene-format.md) or a mesh file (.off .obj .ply .stl).
For a bare mesh, --fit is on and the camera frames the whole fitted mesh from the
direction (2.5, -2.5, 1.8), z up, fov 35 (unless camera options are given).

Camera (override the scene):
  --eye X,Y,Z         eye position            (default 2.5,-2.5,1.8 when any is given)
  --target X,Y,Z      point looked at         (default 0,0,0)
  --up X,Y,Z          up direction            (default 0,0,1)
  --fov DEG           vertical field of view  (default 35)
  --size WxH          output size in px       (default 512x512)
  --fit               fit every mesh: bounding-box centre at the origin, largest side 1

Lines:
  --lines KINDS       kinds drawn: silhouette,border,crease (default all three)
  --crease-angle DEG  dihedral angle above which an edge is a crease (default 60)
  --id-scale K        ID reference image resolution / output resolution (default 1)

Output:
  -o PATTERN          output file; format from the extension (.svg .pdf .png); #### is the
                      zero-padded frame number; repeatable (default: the scene's outputs, or
                      inkline-out/NAME.svg, .pdf and .png)
  --stats FILE.json   per-frame milliseconds of each stage and counts
  -q, --quiet         do not print the paths written
)";

namespace {

[[noreturn]] void bad(const std::string& opt, const std::string& what) {
  throw InputError("option '" + opt + "': " + what);
}

double parse_number(const std::string& opt, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) bad(opt, "'" + text + "' is not a finite number");
  return v;
}

glm::dvec3 parse_vec3(const std::string& opt, const std::string& text) {
  std::stringstream in(text);
  std::string part;
  std::vector<double> v;
  while (std::getline(in, part, ',')) v.push_back(parse_number(opt, part));
  if (v.size() != 3) bad(opt, "expected X,Y,Z, got '" + text + "'");
  return {v[0], v[1], v[2]};
}

}  // namespace

CliCommand parse_command_line(int argc, char** argv) {
  CliCommand cmd;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return cmd;  // the default sample scene
  size_t i = 0;
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    cmd.kind = CliCommand::Kind::Help;
    return cmd;
  }
  if (args[0] == "--version") {
    cmd.kind = CliCommand::Kind::Version;
    return cmd;
  }
  if (args[0] != "render") throw InputError("unknown command '" + args[0] + "' (see inkline --help)");
  ++i;

  RenderArgs& r = cmd.render;
  auto value = [&](const std::string& opt) -> std::string {
    if (i + 1 >= args.size()) bad(opt, "needs a value");
    return args[++i];
  };
  for (; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      cmd.kind = CliCommand::Kind::RenderHelp;
      return cmd;
    } else if (a == "--eye") r.eye = parse_vec3(a, value(a));
    else if (a == "--target") r.target = parse_vec3(a, value(a));
    else if (a == "--up") r.up = parse_vec3(a, value(a));
    else if (a == "--fov") {
      r.fov_deg = parse_number(a, value(a));
      if (!(*r.fov_deg > 0 && *r.fov_deg < 180)) bad(a, "must be between 0 and 180 degrees");
    } else if (a == "--size") {
      const std::string v = value(a);
      int w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w <= 0 ||
          h <= 0 || w > 65536 || h > 65536)
        bad(a, "expected WxH with whole numbers from 1 to 65536, got '" + v + "'");
      r.width = w;
      r.height = h;
    } else if (a == "--fit") r.fit = true;
    else if (a == "--lines") {
      EdgeKind k;
      const std::string v = value(a);
      if (!parse_edge_kinds(v, k)) bad(a, "unknown kind in '" + v + "' (silhouette, border, crease)");
      r.lines = k;
    } else if (a == "--crease-angle") {
      r.crease_angle_deg = parse_number(a, value(a));
      if (*r.crease_angle_deg < 0 || *r.crease_angle_deg > 180) bad(a, "must be between 0 and 180 degrees");
    } else if (a == "--id-scale") {
      r.id_scale = parse_number(a, value(a));
      if (*r.id_scale <= 0 || *r.id_scale > 64) bad(a, "must be greater than 0 and at most 64");
    } else if (a == "-o" || a == "--output") r.outputs.push_back(value(a));
    else if (a == "--stats") r.stats_path = value(a);
    else if (a == "-q" || a == "--quiet") r.quiet = true;
    else if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "' (see inkline render --help)");
    else if (r.input.empty()) r.input = a;
    else throw InputError("unexpected argument '" + a + "': only one INPUT is taken");
  }
  if (r.input.empty()) throw InputError("inkline render: missing INPUT (a scene or mesh file)");
  return cmd;
}

}  // namespace inkline
