// hatch-carry: the carried share of a hatched animation, from the SVG files alone
// (docs/accuracy.md, "Hatching across frames"). For each pair of consecutive frames, the share
// of the later frame's hatch strokes whose two end points lie within 1.5 px of the end points
// of a hatch stroke of the frame before.
//   hatch-carry FRAME1.svg FRAME2.svg ...
#include <cstdio>
#include <exception>
#include <vector>

#include "core/tolerances.h"
#include "pair_summary.h"
#include "support/hatch_carry.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: hatch-carry FRAME1.svg FRAME2.svg ...\n");
    return 2;
  }
  constexpr double kRadiusPx = inkline::tol::kHatchCarriedMeasurePx;  // the "within 1.5 px"
  try {
    std::vector<double> shares;
    std::vector<inkline::test::StrokeEnds> before = inkline::test::hatch_stroke_ends(argv[1]);
    for (int i = 2; i < argc; ++i) {
      const auto next = inkline::test::hatch_stroke_ends(argv[i]);
      const double s = inkline::test::carried_share(before, next, kRadiusPx);
      std::printf("%s\t%zu strokes\tcarried %.4f\n", argv[i], next.size(), s);
      shares.push_back(s);
      before = next;
    }
    inkline::test::print_pair_summary(shares);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hatch-carry: %s\n", e.what());
    return 2;
  }
}
