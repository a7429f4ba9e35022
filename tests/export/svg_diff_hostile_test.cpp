// inkline diff on hostile input (docs/reliability.md, "inkline diff"): each class of the
// "Hardening" issue gets the right result, or an InputError of one line naming the file (exit 2
// from the program), within a generous time bound (a hang guard, not a performance target).
#include "export/svg_diff.h"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "core/errors.h"
#include "core/limits.h"
#include "core/math.h"
#include "core/tolerances.h"
#include "support/cli.h"

using namespace inkline;
namespace fs = std::filesystem;

namespace {

/// Every case finishes well within this (they take milliseconds to a few seconds in an
/// optimised build, up to ten times that under the sanitizers) [s].
constexpr double kHangGuardS = 30.0 * test::kSanitizerSlowdown;

std::string svg(const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\">" + body +
         "</svg>";
}

SvgGeometry parse(const std::string& body) { return parse_svg_geometry(svg(body), "hostile.svg"); }

// Seconds f takes.
double seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The message of the InputError that reading `text` as `source` throws ("" when none), within
// the hang guard; checks that it is one line naming the source.
std::string read_error(const std::string& text, const std::string& source = "hostile.svg") {
  std::string message;
  const double s = seconds([&] {
    try {
      parse_svg_geometry(text, source);
    } catch (const InputError& e) {
      message = e.what();
    }
  });
  EXPECT_LT(s, kHangGuardS);
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind(source, 0), 0u) << message;
  return message;
}

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / "inkline-tests" / "svg_diff_hostile";
  fs::create_directories(d);
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

struct CliRun {
  int code = -1;
  std::string output;  // stdout and stderr
  double seconds = 0;
};

CliRun run(const std::string& args) {
  CliRun r;
  r.seconds = seconds([&] {
    FILE* p = popen(("'" INKLINE_BINARY "' " + args + " 2>&1").c_str(), "r");
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
    const int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  });
  return r;
}

// `inkline diff A B` refuses the input: exit 2, one line naming `names`, within the guard.
void expect_cli_refuses(const std::string& a, const std::string& b, const std::string& names,
                        const std::string& extra = "") {
  const CliRun r = run("diff '" + a + "' '" + b + "' " + extra);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_LT(r.seconds, kHangGuardS);
  ASSERT_FALSE(r.output.empty());
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
  EXPECT_NE(r.output.find(names), std::string::npos) << r.output;
}

std::string nested_groups(int depth, const std::string& inner) {
  std::string s;
  for (int i = 0; i < depth; ++i) s += "<g>";
  s += inner;
  for (int i = 0; i < depth; ++i) s += "</g>";
  return s;
}

// Two <use> of the level below per level, `levels` deep: 2^levels copies of `leaf`.
std::string use_bomb(int levels, const std::string& leaf) {
  std::string s = "<defs><g id=\"l0\">" + leaf + "</g>";
  for (int k = 1; k <= levels; ++k)
    s += "<g id=\"l" + std::to_string(k) + "\"><use xlink:href=\"#l" + std::to_string(k - 1) +
         "\"/><use xlink:href=\"#l" + std::to_string(k - 1) + "\" y=\"1\"/></g>";
  return s + "</defs><use xlink:href=\"#l" + std::to_string(levels) + "\"/>";
}

}  // namespace

// 1. Nesting and <use>: no recursion on the input, limits named in core/limits.h.

TEST(svg_diff_hostile, deep_nesting_is_refused_with_the_limit) {
  const std::string msg = read_error(svg(nested_groups(20000, "<path d=\"M0 0 L1 1\"/>")));
  EXPECT_NE(msg.find(std::to_string(limits::kMaxSvgNestingDepth)), std::string::npos) << msg;
  // Within the limit it reads (the root <svg> is level 1).
  const SvgGeometry g = parse(nested_groups(limits::kMaxSvgNestingDepth - 2, "<path d=\"M0 0 L1 1\"/>"));
  EXPECT_EQ(g.paths, 1u);
  // Nesting inside <defs> that is never drawn costs nothing.
  EXPECT_EQ(parse("<defs>" + nested_groups(20000, "<path d=\"M0 0 L1 1\"/>") + "</defs>").paths, 0u);
}

TEST(svg_diff_hostile, use_bombs_stop_at_the_element_budget) {
  const std::string msg = read_error(svg(use_bomb(31, "<path d=\"M0 0 L1 0\"/>")));
  EXPECT_NE(msg.find(std::to_string(limits::kMaxSvgElements)), std::string::npos) << msg;
  // Empty groups count too: a bomb that draws nothing still stops.
  EXPECT_NE(read_error(svg(use_bomb(31, ""))).find(std::to_string(limits::kMaxSvgElements)), std::string::npos);
  // A cycle stops at the <use> chain limit.
  const std::string cycle = read_error(svg("<g id=\"a\"><path d=\"M0 0 L1 0\"/><use xlink:href=\"#a\"/></g>"));
  EXPECT_NE(cycle.find(std::to_string(limits::kMaxSvgUseDepth)), std::string::npos) << cycle;
  // A small bomb is an ordinary drawing: 2^10 copies.
  EXPECT_EQ(parse(use_bomb(10, "<path d=\"M0 0 L1 0\"/>")).paths, 1024u);
}

TEST(svg_diff_hostile, cli_refuses_deep_and_exploding_drawings) {
  const std::string ok = write("ok.svg", svg("<path d=\"M0 0 L1 1\"/>"));
  const std::string deep = write("deep.svg", svg(nested_groups(20000, "<path d=\"M0 0 L1 1\"/>")));
  const std::string bomb = write("bomb.svg", svg(use_bomb(31, "<path d=\"M0 0 L1 0\"/>")));
  expect_cli_refuses(ok, deep, "deep.svg");
  expect_cli_refuses(bomb, ok, "bomb.svg");
}

// 2. Bounded cost: exact shares and at most 2 length / floor step + 2 measurements per
// segment, whatever --tol and the segments' length.

TEST(svg_diff_hostile, long_segments_cost_no_more_than_short_ones) {
  for (const char* len : {"10000000", "100000000"}) {
    const std::string l(len);
    const SvgGeometry a = parse("<path d=\"M0 0 L" + l + " 0\"/>");
    const SvgGeometry split = parse("<path d=\"M0 0 L" + std::to_string(std::stod(l) / 3) + " 0 L" + l + " 0\"/>");
    const SvgGeometry shifted = parse("<path d=\"M0 0.5 L" + l + " 0.5\"/>");
    DiffResult d, s, t;
    const double secs = seconds([&] {
      d = diff_geometry(a, a, {1.0});
      s = diff_geometry(a, split, {0.0});
      t = diff_geometry(a, shifted, {1.0});
    });
    EXPECT_LT(secs, kHangGuardS);
    EXPECT_TRUE(d.pass);
    EXPECT_EQ(d.hausdorff, 0.0);
    EXPECT_TRUE(s.pass) << "the same line in two pieces is the same geometry at --tol 0";
    EXPECT_DOUBLE_EQ(t.precision, 1.0);
    EXPECT_DOUBLE_EQ(t.recall, 1.0);
    EXPECT_NEAR(t.hausdorff, 0.5, 1e-6);
    EXPECT_LT(s.samples + t.samples, 100u) << "measurements do not grow with the length";
  }
}

TEST(svg_diff_hostile, tiny_tolerances_cost_nothing_and_are_floored) {
  const SvgGeometry a = parse("<path d=\"M0 0 L10 0 L10 10 L0 10\"/>");
  const SvgGeometry b = parse("<path d=\"M0 1e-10 L10 1e-10 L10 10 L0 10\"/>");
  DiffResult fine, coarse, below;
  const double secs = seconds([&] {
    fine = diff_geometry(a, b, {1e-9});
    coarse = diff_geometry(a, b, {1.0});
    below = diff_geometry(a, b, {1e-12});
  });
  EXPECT_LT(secs, kHangGuardS);
  EXPECT_TRUE(fine.pass);
  EXPECT_FALSE(fine.tol_clamped);
  EXPECT_DOUBLE_EQ(fine.tol_used_px, 1e-9);
  EXPECT_LE(fine.samples, coarse.samples + 8) << "a finer --tol measures no more points";
  // Below the floor: raised to it, and the output says so.
  EXPECT_TRUE(below.tol_clamped);
  EXPECT_DOUBLE_EQ(below.tol_used_px, tol::kDiffSamePx);
  EXPECT_NE(diff_text(below, {1e-12}).find("below the floor"), std::string::npos);
  EXPECT_NE(diff_json(below, {1e-12}).find("\"tol_clamped\": true"), std::string::npos);
  // The bound on measurements, on a drawing whose Hausdorff distance needs many of them.
  const SvgGeometry zig = parse("<path d=\"M0 0 L994 0\"/>");  // dots 1 px away every 7 px
  std::string dots;
  for (int i = 0; i <= 994; i += 7) dots += "<line x1=\"" + std::to_string(i) + "\" y1=\"1\" x2=\"" + std::to_string(i) + "\" y2=\"1\"/>";
  const DiffResult z = diff_geometry(zig, parse(dots), {1e-9});
  const double step = std::max(tol::kDiffFloorStepPx, tol::kDiffFloorStepRel * 994);
  EXPECT_LE(double(z.samples), 2 * (z.length_a + z.length_b) / step + 2.0 * (1 + 143));
  EXPECT_NEAR(z.hausdorff, std::hypot(3.5, 1.0), step);
}

TEST(svg_diff_hostile, tol_0_still_means_the_same_geometry) {
  const SvgGeometry a = parse("<path d=\"M 10 10 L 60 10 L 60 60 Z\"/>");
  const SvgGeometry moved = parse("<g transform=\"translate(0.000001,0)\"><path d=\"M 10 10 L 60 10 L 60 60 Z\"/></g>");
  EXPECT_TRUE(diff_geometry(a, a, {0.0, 1.0}).pass);
  EXPECT_FALSE(diff_geometry(a, moved, {0.0, 1.0}).pass);
  EXPECT_FALSE(diff_geometry(a, a, {0.0}).tol_clamped) << "0 is not a tolerance below the floor";
}

TEST(svg_diff_hostile, a_million_path_commands_compare_fast) {
  auto zigzag = [](int n, const char* dy) {  // rows of zigzags 1 px high
    std::string d = "M0 0" + std::string(dy);
    for (int i = 1; i < n; ++i) d += " L" + std::to_string(i % 1000) + " " + std::to_string(i / 1000 + i % 2) + dy;
    return "<path d=\"" + d + "\"/>";
  };
  const SvgGeometry a = parse(zigzag(1000000, ""));
  const SvgGeometry small = parse(zigzag(100000, ""));
  const SvgGeometry moved = parse(zigzag(100000, ".01"));  // moved down by 0.01 px
  DiffResult self, near, exact;
  const double secs = seconds([&] {
    self = diff_geometry(a, a, {0.0});
    near = diff_geometry(small, moved, {0.1});
    exact = diff_geometry(small, moved, {0.0});
  });
  EXPECT_LT(secs, kHangGuardS);
  EXPECT_EQ(a.points, 1000000u);
  EXPECT_TRUE(self.pass);
  EXPECT_DOUBLE_EQ(self.precision, 1.0);
  EXPECT_FALSE(exact.pass);
  EXPECT_NEAR(near.hausdorff, 0.01, tol::kDiffFloorStepPx);
}

// Lines that all cross one point: every pair is within --tol 0 of each other there, so exact
// shares need 10^8 tests and more; refused by the work budget, quickly, naming both files.
TEST(svg_diff_hostile, quadratic_overlap_is_refused_by_the_work_budget) {
  auto star = [](double turn) {
    std::string s;
    const int n = 20000;
    char buf[160];
    for (int k = 0; k < n; ++k) {
      const double a = kPi * k / n + turn;
      std::snprintf(buf, sizeof buf, "<path d=\"M%.9f %.9f L%.9f %.9f\"/>", 500 + 400 * std::cos(a),
                    500 + 400 * std::sin(a), 500 - 400 * std::cos(a), 500 - 400 * std::sin(a));
      s += buf;
    }
    return svg(s);
  };
  const std::string a = write("star.svg", star(0)), b = write("star-turned.svg", star(1e-7));
  std::string msg;
  const double secs = seconds([&] {
    try {
      diff_geometry(read_svg_geometry(a), read_svg_geometry(b), {0.0});
    } catch (const InputError& e) {
      msg = e.what();
    }
  });
  EXPECT_LT(secs, kHangGuardS);
  EXPECT_NE(msg.find("too densely"), std::string::npos) << msg;
  expect_cli_refuses(a, b, "star.svg, ", "--tol 0");
  // At --tol 1 the same lines compare at once (each is within 1 px of its turned copy).
  EXPECT_TRUE(diff_geometry(read_svg_geometry(a), read_svg_geometry(b), {1.0}).pass);
}

// 3. Huge and tiny coordinates: the same drawing is equal, no NaN or infinity anywhere.

TEST(svg_diff_hostile, huge_coordinates_compare_equal_to_themselves) {
  for (const std::string scale : {"1e300", "1e307", "1e-300"}) {
    const std::string body = "<path d=\"M-" + scale + " -" + scale + " L" + scale + " " + scale + " L" + scale +
                             " -" + scale + "\"/><path transform=\"scale(0.5)\" d=\"M0 0 C " + scale + " 0 " +
                             scale + " " + scale + " 0 " + scale + "\"/>";
    const SvgGeometry a = parse(body);
    const SvgGeometry split = parse("<path d=\"M-" + scale + " -" + scale + " L0 0 L" + scale + " " + scale +
                                    " L" + scale + " -" + scale + "\"/><path transform=\"scale(0.5)\" d=\"M0 0 C " +
                                    scale + " 0 " + scale + " " + scale + " 0 " + scale + "\"/>");
    for (const DiffResult& d : {diff_geometry(a, a, {1.0}), diff_geometry(a, a, {0.0}), diff_geometry(a, split, {0.0})}) {
      EXPECT_DOUBLE_EQ(d.precision, 1.0) << scale;
      EXPECT_DOUBLE_EQ(d.recall, 1.0) << scale;
      EXPECT_TRUE(d.pass) << scale;
      EXPECT_TRUE(std::isfinite(d.hausdorff) && std::isfinite(d.length_a) && std::isfinite(d.tol_used_px)) << scale;
      EXPECT_GT(d.length_a, 0.0) << scale;
      const std::string json = diff_json(d, {1.0});
      EXPECT_EQ(json.find("null"), std::string::npos) << json;
    }
  }
  const std::string huge = write("huge.svg", svg("<path d=\"M-1e300 -1e300 L1e300 1e300 L1e300 -1e300\"/>"));
  const CliRun r = run("diff '" + huge + "' '" + huge + "' --json");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("\"precision\": 1,"), std::string::npos) << r.output;
  // Non-finite numbers stay an error.
  EXPECT_NE(read_error(svg("<path d=\"M0 0 L1e400 0\"/>")).find("non-finite"), std::string::npos);
  EXPECT_NE(read_error(svg("<path transform=\"scale(1e300)\" d=\"M0 0 L1e300 0\"/>")).find("non-finite"),
            std::string::npos);
  EXPECT_THROW(diff_polylines({{{0, 0}, {NAN, 1}}}, {{{0, 0}, {1, 1}}}), InputError);
}

// 4. Curves whose control points leave the chord are flattened within the tolerance.

TEST(svg_diff_hostile, a_cubic_doubling_back_is_not_its_chord) {
  const SvgGeometry c = parse("<path d=\"M0 0 C1000 1000 -1000 -1000 10 10\"/>");
  const SvgGeometry l = parse("<path d=\"M0 0 L10 10\"/>");
  const DiffResult d = diff_geometry(c, l, {1.0});
  EXPECT_FALSE(d.pass);
  EXPECT_LT(d.precision, 0.1);
  EXPECT_DOUBLE_EQ(d.recall, 1.0);
  // It reaches s = ±288.7 along the diagonal (s(t) = 3000 t (1-t) (1-2t) + 10 t³).
  EXPECT_NEAR(d.hausdorff, 401.33, 0.03);
  EXPECT_EQ(run("diff '" + write("c.svg", svg("<path d=\"M0 0 C1000 1000 -1000 -1000 10 10\"/>")) + "' '" +
                write("l.svg", svg("<path d=\"M0 0 L10 10\"/>")) + "'").code, 1);
  // The quadratic and smooth forms too.
  EXPECT_FALSE(diff_geometry(parse("<path d=\"M0 0 Q-500 -500 10 10\"/>"), l, {1.0}).pass);
  EXPECT_FALSE(diff_geometry(parse("<path d=\"M0 0 S-500 -500 10 10\"/>"), l, {1.0}).pass);
}

// Random cubics, tame and wild, at sizes from 1 px to 10^9 px: every point of the true curve
// is within the flattening tolerance of the polyline (the vertices are points of the curve).
TEST(svg_diff_hostile, any_curve_is_flattened_within_the_tolerance) {
  std::mt19937_64 rng(7);
  const double flatten = SvgReadOptions{}.flatten_tol_px;
  const double secs = seconds([&] {
    for (double size : {1.0, 100.0, 1e4, 1e6, 1e9}) {
      std::uniform_real_distribution<double> u(-size, size);
      for (int k = 0; k < 12; ++k) {
        std::array<glm::dvec2, 4> p;
        for (auto& q : p) q = {u(rng), u(rng)};
        if (k % 3 == 0) p[1] = p[0] + 50.0 * (p[3] - p[0]), p[2] = p[3] - 50.0 * (p[3] - p[0]);  // on the chord's line
        char d[256];
        std::snprintf(d, sizeof d, "<path d=\"M%.17g %.17g C%.17g %.17g %.17g %.17g %.17g %.17g\"/>", p[0].x, p[0].y,
                      p[1].x, p[1].y, p[2].x, p[2].y, p[3].x, p[3].y);
        const SvgGeometry g = parse(d);
        ASSERT_EQ(g.polylines.size(), 1u);
        const std::vector<glm::dvec2>& line = g.polylines[0];
        EXPECT_LT(line.size(), size_t(1) << 17) << size;
        // The tolerance the reader promises (svg_diff.h), plus rounding.
        glm::dvec2 lo(INFINITY), hi(-INFINITY);
        double mag = 0;
        for (auto q : p) lo = glm::min(lo, q), hi = glm::max(hi, q), mag = std::max({mag, std::abs(q.x), std::abs(q.y)});
        const double tol = std::max({flatten, tol::kDiffFlattenRel * std::max(hi.x - lo.x, hi.y - lo.y),
                                     tol::kDiffSameRel * mag}) * (1 + 1e-6) + 1e-14 * mag;
        for (int i = 0; i <= 256; ++i) {
          const glm::dvec2 c = cubic_point(p[0], p[1], p[2], p[3], i / 256.0);
          double best = INFINITY;
          for (size_t j = 0; j + 1 < line.size() && best > tol; ++j) best = std::min(best, distance_to_segment(c, line[j], line[j + 1]));
          ASSERT_LE(best, tol) << "size " << size << " curve " << k << " t " << i / 256.0;
        }
      }
    }
    // Control points at 10^300 with ends at 0: bounded, finite.
    const SvgGeometry g = parse("<path d=\"M0 0 C1e300 1e300 -1e300 -1e300 10 10\"/>");
    EXPECT_LT(g.points, size_t(1) << 17);
  });
  EXPECT_LT(secs, kHangGuardS);
}

// 5. Control characters: not XML, refused naming the file and line, never a path cut short.

TEST(svg_diff_hostile, control_characters_are_refused_not_cut) {
  const std::vector<std::string> controls{"&#0;", "&#x0;", "&#x00000;", "&#1;", "&#x1F;", "&#27;",
                                          std::string(1, '\0'), std::string(1, '\x01'), std::string(1, '\x1b')};
  for (const std::string& bad : controls) {
    const std::string text = svg("\n<path d=\"M0 0 L10 10" + bad + " L50 50\"/>");
    const std::string msg = read_error(text);
    EXPECT_NE(msg.find("hostile.svg:2:"), std::string::npos) << msg;  // the line of the character
    EXPECT_NE(msg.find("not"), std::string::npos) << msg;
  }
  // Tab, LF and CR, raw or as references, are whitespace in path data.
  const SvgGeometry g = parse("<path d=\"M0 0&#9;L10 10&#10;L50&#13;50\"/>");
  ASSERT_EQ(g.polylines.size(), 1u);
  EXPECT_EQ(g.polylines[0].size(), 3u);
  // In UTF-16 too.
  std::string wide = "\xFF\xFE";
  for (char c : svg("<path d=\"M0 0 L1 1&#0; L5 5\"/>")) wide += std::string{c, '\0'};
  EXPECT_NE(read_error(wide).find("&#0;"), std::string::npos);
  const std::string file = write("nul.svg", svg("<path d=\"M0 0 L10 10&#0; L50 50\"/>"));
  expect_cli_refuses(file, write("line.svg", svg("<path d=\"M0 0 L10 10\"/>")), "nul.svg");
}

// Messages: one line, a short escaped excerpt at most, never the file's contents.
TEST(svg_diff_hostile, messages_are_one_short_line) {
  const std::string junk(100000, 'q');
  const std::vector<std::string> bodies{
      "<path d=\"M0 0 L&#10;&#10;" + junk + "\"/>",          "<path d=\"M0 0 L1 1 Z 5" + junk + "\"/>",
      "<path transform=\"" + junk + "&#10;(1)\" d=\"M0 0\"/>", "<use xlink:href=\"#&#10;" + junk + "\"/>",
      "<polyline points=\"1 2 &#10;x" + junk + "\"/>",        "<path d=\"M0 0 \xC3\xA9" + junk + "\"/>"};
  for (const std::string& body : bodies) {
    const std::string msg = read_error(svg(body));
    EXPECT_FALSE(msg.empty());
    EXPECT_LT(msg.size(), 160u) << msg;
    EXPECT_EQ(msg.find("qqqqqqqqqqqqqqqqqqqqqqqqqq"), std::string::npos) << msg;
  }
  // A file name with a newline is escaped too.
  std::string msg;
  try {
    parse_svg_geometry("<svg><path d=\"M0 0 A 1 1 0 0 1 2 2\"/></svg>", "two\nlines.svg");
  } catch (const InputError& e) {
    msg = e.what();
  }
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_NE(msg.find("two\\nlines.svg"), std::string::npos) << msg;
}
