#include "cli/diff_command.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/options.h"
#include "core/errors.h"
#include "core/limits.h"
#include "core/tolerances.h"
#include "export/svg_diff.h"

namespace inkline {

namespace {

// The help, its figures from the named limits and tolerances.
std::string diff_help() {
  auto n = [](auto v) { return std::to_string(v); };
  auto g = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  auto pow2 = [](double v) { return "2^" + std::to_string(std::ilogb(v)); };
  return "Usage: inkline diff A.svg B.svg [--tol PX] [--min R] [--scale-b F] [--layer NAME] [--json]\n\n"
         "Compares two vector drawings (paths, polylines, polygons, lines, rects, <use>, group\n"
         "transforms; curves flattened to " + g(SvgReadOptions{}.flatten_tol_px) +
         " px). Prints precision (share of A's length within PX\n"
         "of B) and recall (share of B's length within PX of A), both exact, the symmetric\n"
         "Hausdorff distance (at most one floor step, " + g(tol::kDiffFloorStepPx) + " px or " +
         pow2(tol::kDiffFloorStepRel) + " of the largest\n"
         "|coordinate|, below the truth), and path and point counts.\n"
         "  --tol PX   match distance in px (default " + g(DiffOptions{}.tol_px) +
         "); 0: the same geometry, within the floor\n"
         "             (" + g(tol::kDiffSamePx) + " px or " + pow2(tol::kDiffSameRel) +
         " of the largest |coordinate|: their rounding).\n"
         "             A PX below the floor is raised to it, with a note (JSON: tol_used_px).\n"
         "  --min R    pass when precision and recall are both at least R (default " +
         g(DiffOptions{}.min_score) + ")\n"
         "  --scale-b F  B's coordinates are multiplied by F (> 0) before comparing: a drawing\n"
         "             made at another size (--scale-b 0.125: a 4096 px render against a\n"
         "             512 px one); PX stays in A's px\n"
         "  --layer NAME  compare only what lies inside a <g> whose id contains NAME in both\n"
         "             files (an inkline layer: hidden, lines, hatching); a file without one\n"
         "             is refused\n"
         "  --json     print the figures as one JSON object\n"
         "Refused as bad input (exit 2): control characters (&#0; too), arcs, non-finite numbers,\n"
         "nesting deeper than " + n(limits::kMaxSvgNestingDepth) + " levels, <use> chains longer than " +
         n(limits::kMaxSvgUseDepth) + ", more than " + n(limits::kMaxSvgElements) +
         "\nelements after <use> expansion or " + n(limits::kMaxSvgPoints) + " points after flattening, and pairs\n"
         "overlapping too densely to compare exactly (over " + n(limits::kMaxDiffTestsPerSegment) +
         " tests per segment).\n"
         "Exit codes: 0 the drawings match, 1 they do not, 2 unreadable input or bad options.\n";
}

const std::string kDiffHelpText = diff_help();

}  // namespace

const char* const kDiffHelp = kDiffHelpText.c_str();

int diff_command(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::vector<std::string> files;
  DiffOptions opt;
  bool json = false;
  double scale_b = 1.0;
  SvgReadOptions read;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw InputError("option " + quote(a) + ": needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kDiffHelp;
      return 0;
    } else if (a == "--tol") {
      opt.tol_px = parse_number(a, value());
      if (opt.tol_px < 0) throw InputError("option '--tol': must not be negative");
    } else if (a == "--min") {
      opt.min_score = parse_number(a, value());
      if (opt.min_score < 0 || opt.min_score > 1) throw InputError("option '--min': must be between 0 and 1");
    } else if (a == "--scale-b") {
      scale_b = parse_number(a, value());
      if (!(scale_b > 0) || !std::isfinite(scale_b)) throw InputError("option '--scale-b': must be greater than 0");
    } else if (a == "--layer") {
      read.layer = value();
      if (read.layer.empty() || read.layer.find_first_of("\"<>& \t\n") != std::string::npos)
        throw InputError("option '--layer': expected a layer name (the id of a <g>, or part of it), got " +
                         quote(read.layer));
    } else if (a == "--json") {
      json = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option " + quote(a) + " (see inkline diff --help)");
    } else {
      files.push_back(a);
    }
  }
  if (files.size() != 2) throw InputError("inkline diff: expected two SVG files (see inkline diff --help)");
  const SvgGeometry a = read_svg_geometry(files[0], read);
  SvgGeometry b = read_svg_geometry(files[1], read);
  if (scale_b != 1.0)
    for (auto& line : b.polylines)
      for (glm::dvec2& p : line) p *= scale_b;
  DiffResult r;
  try {
    r = diff_geometry(a, b, opt);
  } catch (const InputError& e) {  // too dense a pair: name both files
    std::string what = e.what();
    const std::string prefix = "inkline diff: ";
    if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
    throw InputError(files[0] + ", " + files[1], what);
  }
  std::cout << (json ? diff_json(r, opt) : diff_text(r, opt));
  return r.pass ? 0 : 1;
}

}  // namespace inkline
