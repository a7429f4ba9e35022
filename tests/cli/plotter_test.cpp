// Plotter mode end to end (docs/pipeline.md, "Plotter mode"): inkline's --plotter output
// against what plotter users run today (vpype's linemerge + linesort on the plain centerline
// output, tests/support/vpype_baseline.h), on the real meshes; nothing lost or added
// (inkline diff), no collinear overlap left, and bad values refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/units.h"
#include "support/cli.h"
#include "support/scenes.h"
#include "support/svg_paths.h"
#include "support/vpype_baseline.h"

namespace fs = std::filesystem;

namespace {

using inkline::test::CommandRun;
using inkline::test::Line;
CommandRun run(const std::string& args, const std::string& cwd) { return inkline::test::run_inkline(args, cwd); }

const std::string kMeshes = INKLINE_SOURCE_DIR "/samples/meshes/";

// The number after "key": at or after `from` in a JSON text (NaN when absent).
double json_number(const std::string& json, const std::string& key, size_t from = 0) {
  const size_t at = json.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return NAN;
  return std::stod(json.substr(at + key.size() + 4));
}

size_t count_lines(const std::vector<std::vector<Line>>& layers) {
  size_t n = 0;
  for (const auto& l : layers) n += l.size();
  return n;
}

struct Figures {
  double baseline_px = 0.0, plotter_px = 0.0;
  size_t baseline_strokes = 0, plotter_strokes = 0, input_strokes = 0;
};

// Renders the mesh plain and with --plotter (extra flags for both), checks the plotter
// output against the vpype baseline of the plain one, and returns the figures.
Figures compare(const std::string& mesh, const std::string& extra, const std::string& dir) {
  Figures f;
  const CommandRun a = run("render '" + kMeshes + mesh + "' " + extra + " -q -o a.svg", dir);
  EXPECT_EQ(a.code, 0) << a.output;
  const CommandRun b = run("render '" + kMeshes + mesh + "' " + extra + " --plotter -q -o b.svg --stats b.json", dir);
  EXPECT_EQ(b.code, 0) << b.output;
  if (a.code != 0 || b.code != 0) return f;

  std::vector<Line> baseline;
  for (const std::vector<Line>& layer : inkline::test::svg_pen_layers(dir + "/a.svg")) {
    f.input_strokes += layer.size();
    const std::vector<Line> sorted = inkline::test::vpype_linesort(
        inkline::test::vpype_linemerge(layer, inkline::test::kVpypeMergeTolPx));
    f.baseline_px += inkline::test::pen_up_travel(sorted);  // each pen from home, as inkline
    f.baseline_strokes += sorted.size();
  }
  const auto plotted = inkline::test::svg_pen_layers(dir + "/b.svg");
  for (const auto& layer : plotted) f.plotter_px += inkline::test::pen_up_travel(layer);
  f.plotter_strokes = count_lines(plotted);

  // The stats say the same travel (the file's coordinates are rounded) and path count.
  const std::string json = inkline::test::slurp(dir + "/b.json");
  const size_t plot = json.find("\"plot\": {");
  EXPECT_NE(plot, std::string::npos) << json;

  EXPECT_LE(f.plotter_px, 0.9 * f.baseline_px);
  // No more strokes than the baseline, but for the paths cut where their middle lay on
  // another's line: the baseline draws that stretch twice, --plotter once and lifts the pen.
  const double cut = json_number(json, "paths_before", plot) - json_number(json, "strokes", plot);
  EXPECT_LE(double(f.plotter_strokes), double(f.baseline_strokes) + cut);
  if (extra.empty()) {  // the plain centerlines: none
    EXPECT_LE(f.plotter_strokes, f.baseline_strokes);
  }
  EXPECT_EQ(inkline::test::collinear_overlaps(plotted), 0u);
  const CommandRun diff = run("diff --tol 0.5 a.svg b.svg", dir);
  EXPECT_EQ(diff.code, 0) << diff.output;

  EXPECT_NEAR(json_number(json, "pen_up_mm", plot), f.plotter_px * inkline::kDefaultMmPerPx,
              1e-3 * f.plotter_px);
  EXPECT_EQ(json_number(json, "paths", plot), double(f.plotter_strokes));
  std::cout << "[plotter] " << mesh << " " << extra << ": strokes " << f.input_strokes << ", vpype baseline "
            << f.baseline_strokes << " paths, pen-up " << f.baseline_px * inkline::kDefaultMmPerPx
            << " mm; --plotter " << f.plotter_strokes << " paths, pen-up "
            << f.plotter_px * inkline::kDefaultMmPerPx << " mm (" << f.plotter_px / f.baseline_px
            << " x); ms.plot " << json_number(json, "plot") << "\n";
  return f;
}

class PlotterMesh : public testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(PlotterMesh, beats_vpype_and_loses_nothing) {
  const std::string mesh = GetParam().first;
  if (!fs::exists(kMeshes + mesh)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = inkline::test::fresh_dir(std::string("plotter-") + GetParam().first + "-" +
                                                   (GetParam().second[0] ? "hatch" : "plain"));
  compare(mesh, GetParam().second, dir);
}

INSTANTIATE_TEST_SUITE_P(plotter, PlotterMesh,
                         testing::Values(std::pair{"fandisk.off", ""}, std::pair{"armadillo.off", ""},
                                         std::pair{"fandisk.off", "--hatch"}, std::pair{"armadillo.off", "--hatch"}),
                         [](const auto& i) {
                           std::string n = i.param.first;
                           n = n.substr(0, n.find('.'));
                           return n + (i.param.second[0] ? "_hatched" : "_plain");
                         });

// Outline styles fall back to their centerlines: no fill, no opacity, in the file.
TEST(plotter, outline_styles_are_drawn_as_opaque_centerlines) {
  if (!fs::exists(kMeshes + "fandisk.off")) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = inkline::test::fresh_dir("plotter-styles");
  const CommandRun r = run("render '" + kMeshes + "fandisk.off' --style brush --plotter -q -o b.svg", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  size_t n = 0;
  for (const inkline::test::SvgPath& p : inkline::test::svg_paths(dir + "/b.svg")) {
    ++n;
    EXPECT_EQ(inkline::test::style_value(p.style, "fill"), "none") << p.style;
    const std::string opacity = inkline::test::style_value(p.style, "stroke-opacity");
    EXPECT_TRUE(opacity.empty() || opacity == "1") << p.style;
    EXPECT_TRUE(inkline::test::style_value(p.style, "stroke-dasharray").empty()) << p.style;
  }
  EXPECT_GT(n, 10u);
  // The same run twice writes the same file.
  ASSERT_EQ(run("render '" + kMeshes + "fandisk.off' --style brush --plotter -q -o c.svg", dir).code, 0);
  EXPECT_EQ(inkline::test::slurp(dir + "/b.svg"), inkline::test::slurp(dir + "/c.svg"));
}

// Each bad value: exit 2, one line naming the option (or attribute) and the problem, no file.
TEST(plotter, bad_values_are_refused_with_one_line_and_nothing_written) {
  const std::string dir = inkline::test::fresh_dir("plotter-bad");
  std::ofstream(dir + "/m.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  std::ofstream(dir + "/s.xml") << "<inkline>\n  <mesh file=\"m.off\"/>\n  <output plotter=\"yes\"/>\n</inkline>\n";
  std::ofstream(dir + "/j.xml")
      << "<inkline>\n  <mesh file=\"m.off\"/>\n  <output plotter=\"true\" plotter-join=\"-1\"/>\n</inkline>\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"m.off --plotter --plotter-join -0.5 -o x.svg", "'--plotter-join'"},
      {"m.off --plotter --plotter-join 11 -o x.svg", "'--plotter-join'"},
      {"m.off --plotter --plotter-join abc -o x.svg", "'--plotter-join'"},
      {"m.off --plotter-join nan -o x.svg", "'--plotter-join'"},
      {"s.xml -o x.svg", "'plotter'"},
      {"j.xml -o x.svg", "'plotter-join'"},
  };
  for (const auto& [args, names] : cases) {
    SCOPED_TRACE(args);
    const CommandRun r = run("render " + args, dir);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(names), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/x.svg"));
  }
}

}  // namespace
