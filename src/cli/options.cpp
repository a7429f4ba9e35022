#include "cli/options.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/errors.h"
#include "stylize/style.h"

namespace inkline {

const char* const kMainHelp = R"(inkline: vector line illustrations of 3D triangle meshes

Usage:
  inkline                      render the default sample scene into ./inkline-out/
  inkline render INPUT [options]
                               render a scene file (.xml) or a mesh (.off .obj .ply .stl)
  inkline render --help        the render options
  inkline diff A.svg B.svg [--tol PX] [--min R] [--json]
                               compare two drawings (exit 0 same, 1 different)
  inkline bench-accuracy [...] the speed / accuracy table of docs/accuracy.md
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
  --visibility MODE   id (the ID reference image, default) or exact (object space, the
                      reference of docs/accuracy.md; slower)

Style (docs/styles.md):
  --style PRESET      draw the lines with a preset style: ink, brush (filled outlines),
                      sketchy, technical (centerlines); default: the scene's <style>s, or
                      plain 1.5 px centerlines
  --clean-outlines    make every outline polygon simple (CGAL Boolean operations), for
                      cutting plotters and print RIPs

Linking (docs/pipeline.md, "Overlap correction and linking"):
  --linking MODE      hybrid (overlap correction + image-space linking, default) or naive
                      (chain edges meeting at mesh vertices, for comparison)
  --link-angle DEG    largest angle between linked segments, theta_max (default 45)
  --link-gap PX       largest gap between linked segment ends, D_max (default 2)
  --merge-angle DEG   segments closer to parallel than this are merged (default 1)
  --absorb PX         segments lying wholly within PX of longer ones are dropped as
                      parasites before linking (default 1; 0 keeps them)
  --color-paths       draw each path in its own colour, to see how segments were linked
                      (plain lines only; ignored with --style)
  --smooth PX         draw each path as cubic Beziers within PX of it (default 0: off)

Hatching (docs/pipeline.md, "Hatching"):
  --hatch             shade the surfaces with pen strokes matching the Lambert tone (off)
  --light X,Y,Z       direction towards the infinite light (default: the scene's, -1,-2,2)
  --hatch-density D   stroke density: below 1 sparser and lighter; from 1 up the tone is matched (default 1)
  --hatch-min-length PX  strokes shorter than this are dropped (default 4)
  --hatch-steps N     1 px steps from the centre point along the stroke, each way (default 10)
  --hatch-tolerance T stop when the largest tone difference (0-255) is below T (default 24)
  --hatch-wiggle PX   displacement of the Bezier control points (default 1)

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

glm::dvec3 parse_vec3(const std::string& opt, const std::string& text) {
  std::stringstream in(text);
  std::string part;
  std::vector<double> v;
  while (std::getline(in, part, ',')) v.push_back(parse_number(opt, part));
  if (v.size() != 3) bad(opt, "expected X,Y,Z, got '" + text + "'");
  return {v[0], v[1], v[2]};
}

}  // namespace

double parse_number(const std::string& opt, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) bad(opt, "'" + text + "' is not a finite number");
  return v;
}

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
    else if (a == "--visibility") {
      r.visibility = value(a);
      if (r.visibility != "id" && r.visibility != "exact") bad(a, "expected 'id' or 'exact', got '" + r.visibility + "'");
    }
    else if (a == "--style") {
      r.style = value(a);
      const auto& names = style_preset_names();
      if (std::find(names.begin(), names.end(), r.style) == names.end())
        bad(a, "unknown preset '" + r.style + "' (ink, brush, sketchy, technical)");
    } else if (a == "--clean-outlines") r.clean_outlines = true;
    else if (a == "--color-paths") r.color_paths = true;
    else if (a == "--linking") {
      r.linking = value(a);
      if (*r.linking != "hybrid" && *r.linking != "naive") bad(a, "expected 'hybrid' or 'naive', got '" + *r.linking + "'");
    } else if (a == "--link-angle" || a == "--merge-angle") {
      const double v = parse_number(a, value(a));
      if (!(v > 0 && v <= 180)) bad(a, "must be greater than 0 and at most 180 degrees");
      (a == "--link-angle" ? r.link_angle_deg : r.merge_angle_deg) = v;
    } else if (a == "--link-gap" || a == "--smooth" || a == "--absorb") {
      const double v = parse_number(a, value(a));
      if (v < 0 || v > 1000) bad(a, "must be between 0 and 1000 px");
      (a == "--link-gap" ? r.link_gap_px : a == "--smooth" ? r.smooth_px : r.absorb_px) = v;
    }
    else if (a == "--hatch") r.hatch = true;
    else if (a == "--light") {
      r.light = parse_vec3(a, value(a));
      if (glm::length(*r.light) == 0.0) bad(a, "the light direction is zero");
    } else if (a == "--hatch-density") {
      r.hatch_density = parse_number(a, value(a));
      if (!(*r.hatch_density > 0 && *r.hatch_density <= 100)) bad(a, "must be greater than 0 and at most 100");
    } else if (a == "--hatch-min-length" || a == "--hatch-wiggle") {
      const double v = parse_number(a, value(a));
      if (v < 0 || v > 1000) bad(a, "must be between 0 and 1000 px");
      (a == "--hatch-min-length" ? r.hatch_min_length_px : r.hatch_wiggle_px) = v;
    } else if (a == "--hatch-tolerance") {
      r.hatch_tolerance = parse_number(a, value(a));
      if (!(*r.hatch_tolerance > 0 && *r.hatch_tolerance <= 255)) bad(a, "must be greater than 0 and at most 255");
    } else if (a == "--hatch-steps") {
      const double v = parse_number(a, value(a));
      if (v != std::floor(v) || v < 1 || v > 10000) bad(a, "must be a whole number from 1 to 10000");
      r.hatch_steps = int(v);
    }
    else if (a == "-q" || a == "--quiet") r.quiet = true;
    else if (!a.empty() && a[0] == '-') throw InputError("unknown option '" + a + "' (see inkline render --help)");
    else if (r.input.empty()) r.input = a;
    else throw InputError("unexpected argument '" + a + "': only one INPUT is taken");
  }
  if (r.input.empty()) throw InputError("inkline render: missing INPUT (a scene or mesh file)");
  return cmd;
}

}  // namespace inkline
