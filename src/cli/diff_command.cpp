#include "cli/diff_command.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "cli/options.h"
#include "core/errors.h"
#include "export/svg_diff.h"

namespace inkline {

const char* const kDiffHelp = R"(Usage: inkline diff A.svg B.svg [--tol PX] [--min R] [--json]

Compares two vector drawings (paths, polylines, polygons, lines, rects, <use>, group
transforms; curves flattened). Prints precision (share of A's length within PX of B),
recall (share of B's length within PX of A), the symmetric Hausdorff distance, and path
and point counts.
  --tol PX   match distance in px (default 1); 0: the same geometry (within 1e-9 px)
  --min R    pass when precision and recall are both at least R (default 0.999)
  --json     print the figures as one JSON object
Exit codes: 0 the drawings match, 1 they do not, 2 unreadable input or bad options.
)";


int diff_command(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::vector<std::string> files;
  DiffOptions opt;
  bool json = false;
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
    } else if (a == "--json") {
      json = true;
    } else if (!a.empty() && a[0] == '-') {
      throw InputError("unknown option " + quote(a) + " (see inkline diff --help)");
    } else {
      files.push_back(a);
    }
  }
  if (files.size() != 2) throw InputError("inkline diff: expected two SVG files (see inkline diff --help)");
  const SvgGeometry a = read_svg_geometry(files[0]);
  const SvgGeometry b = read_svg_geometry(files[1]);
  const DiffResult r = diff_geometry(a, b, opt);
  std::cout << (json ? diff_json(r, opt) : diff_text(r, opt));
  return r.pass ? 0 : 1;
}

}  // namespace inkline
