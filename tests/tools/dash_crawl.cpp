// dash-crawl: the crawl of a dashed animation, from the SVG files alone (docs/accuracy.md,
// "Coherence"). For each pair of consecutive frames, the share of the later frame's dash
// centres farther than P/8 from every dash centre of the frame before.
//   dash-crawl [--causes] PERIOD_PX FRAME1.svg FRAME2.svg ...
// --causes adds, for each pair and in all, why the jumped dashes jumped (support/dash_crawl.h,
// JumpCauses), as shares of all the dashes.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "pair_summary.h"
#include "support/dash_crawl.h"

int main(int argc, char** argv) {
  const bool causes = argc > 1 && std::string(argv[1]) == "--causes";
  const int first = causes ? 2 : 1;  // PERIOD_PX
  if (argc < first + 3) {
    std::fprintf(stderr, "usage: dash-crawl [--causes] PERIOD_PX FRAME1.svg FRAME2.svg ...\n");
    return 2;
  }
  try {
    const double period = std::atof(argv[first]);
    if (!(period > 0.0)) throw std::runtime_error("PERIOD_PX must be > 0");
    std::vector<double> shares;
    inkline::test::JumpCauses all;
    std::vector<glm::dvec2> before = inkline::test::dash_centres(argv[first + 1]);
    for (int i = first + 2; i < argc; ++i) {
      const std::vector<glm::dvec2> next = inkline::test::dash_centres(argv[i]);
      const double s = inkline::test::jumped_share(before, next, period / 8.0);
      std::printf("%s\t%zu dashes\tjumped %.4f", argv[i], next.size(), s);
      if (causes) {
        const inkline::test::JumpCauses c = inkline::test::jump_causes(argv[i - 1], argv[i], period / 8.0);
        const double n = c.dashes > 0 ? double(c.dashes) : 1.0;
        std::printf("\tline moved %.4f (no line %.4f)\tend crossed %.4f\tpattern at end %.4f\tpattern inside %.4f",
                    double(c.line_moved) / n, double(c.no_line) / n, double(c.end_crossed) / n,
                    double(c.pattern_at_end) / n, double(c.pattern_inside) / n);
        all.dashes += c.dashes, all.jumped += c.jumped, all.line_moved += c.line_moved, all.no_line += c.no_line;
        all.end_crossed += c.end_crossed, all.pattern_at_end += c.pattern_at_end;
        all.pattern_inside += c.pattern_inside;
      }
      std::printf("\n");
      shares.push_back(s);
      before = next;
    }
    inkline::test::print_pair_summary(shares);
    if (causes && all.dashes > 0) {
      const double n = double(all.dashes);
      std::printf("causes, of all %zu dashes\tjumped %.4f\tline moved %.4f (no line %.4f)\tend crossed %.4f"
                  "\tpattern at end %.4f\tpattern inside %.4f\n",
                  all.dashes, double(all.jumped) / n, double(all.line_moved) / n, double(all.no_line) / n,
                  double(all.end_crossed) / n, double(all.pattern_at_end) / n, double(all.pattern_inside) / n);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dash-crawl: %s\n", e.what());
    return 2;
  }
}
