// dash-crawl: the crawl of a dashed animation, from the SVG files alone (docs/accuracy.md,
// "Coherence"). For each pair of consecutive frames, the share of the later frame's dash
// centres farther than P/8 from every dash centre of the frame before.
//   dash-crawl PERIOD_PX FRAME1.svg FRAME2.svg ...
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "pair_summary.h"
#include "support/dash_crawl.h"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: dash-crawl PERIOD_PX FRAME1.svg FRAME2.svg ...\n");
    return 2;
  }
  try {
    const double period = std::atof(argv[1]);
    if (!(period > 0.0)) throw std::runtime_error("PERIOD_PX must be > 0");
    std::vector<double> shares;
    std::vector<glm::dvec2> before = inkline::test::dash_centres(argv[2]);
    for (int i = 3; i < argc; ++i) {
      const std::vector<glm::dvec2> next = inkline::test::dash_centres(argv[i]);
      const double s = inkline::test::jumped_share(before, next, period / 8.0);
      std::printf("%s\t%zu dashes\tjumped %.4f\n", argv[i], next.size(), s);
      shares.push_back(s);
      before = next;
    }
    inkline::test::print_pair_summary(shares);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dash-crawl: %s\n", e.what());
    return 2;
  }
}
