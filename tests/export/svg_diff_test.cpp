// inkline diff: parsing (commands, transforms, use), the metrics, and the CLI exit codes.
#include "export/svg_diff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "export/write_frame.h"

using namespace inkline;
namespace fs = std::filesystem;

namespace {

std::string svg(const std::string& body) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
         "width=\"100\" height=\"100\">" + body + "</svg>";
}

SvgGeometry parse(const std::string& body) { return parse_svg_geometry(svg(body), "test.svg"); }

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / "inkline-tests" / "svg_diff";
  fs::create_directories(d);
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

int run(const std::string& args) {
  const int rc = std::system((std::string(INKLINE_BINARY) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

const char* kDrawing = R"S(<g><path d="M 10 10 L 60 10 L 60 60 Z"/><polyline points="5,80 50,90 95,80"/>
  <line x1="20" y1="20" x2="40" y2="45"/><path d="M 70 20 C 90 20 90 50 70 50"/></g>)S";

}  // namespace

TEST(svg_diff, identical_drawings_score_one) {
  const SvgGeometry a = parse(kDrawing);
  EXPECT_EQ(a.paths, 4u);
  const DiffResult d = diff_geometry(a, a, {1.0});
  EXPECT_DOUBLE_EQ(d.precision, 1.0);
  EXPECT_DOUBLE_EQ(d.recall, 1.0);
  EXPECT_LT(d.hausdorff, 1e-12);
  EXPECT_TRUE(d.pass);
  EXPECT_EQ(d.paths_a, 4u);
  EXPECT_EQ(d.points_a, d.points_b);
}

TEST(svg_diff, shifted_by_2px_fails_at_tol_1_and_passes_at_tol_3) {
  const SvgGeometry a = parse(kDrawing);
  const SvgGeometry b = parse(std::string("<g transform=\"translate(2,0)\">") + kDrawing + "</g>");
  const DiffResult d1 = diff_geometry(a, b, {1.0});
  EXPECT_FALSE(d1.pass);
  EXPECT_LT(d1.precision, 0.999);
  EXPECT_NEAR(d1.hausdorff, 2.0, 1e-6);
  const DiffResult d3 = diff_geometry(a, b, {3.0});
  EXPECT_TRUE(d3.pass);
  EXPECT_DOUBLE_EQ(d3.precision, 1.0);
  EXPECT_DOUBLE_EQ(d3.recall, 1.0);
}

// --tol 0 asks for the same geometry: the drawing itself matches, the same drawing moved by
// a millionth of a pixel does not.
TEST(svg_diff, tol_0_is_the_same_geometry) {
  const SvgGeometry a = parse(kDrawing);
  const DiffResult same = diff_geometry(a, a, {0.0, 1.0});
  EXPECT_TRUE(same.pass);
  EXPECT_DOUBLE_EQ(same.precision, 1.0);
  EXPECT_DOUBLE_EQ(same.recall, 1.0);
  const SvgGeometry moved = parse(std::string("<g transform=\"translate(0.000001,0)\">") + kDrawing + "</g>");
  const DiffResult d = diff_geometry(a, moved, {0.0, 1.0});
  EXPECT_FALSE(d.pass);
  EXPECT_LT(d.precision, 0.5);
  EXPECT_TRUE(diff_geometry(a, moved, {0.01, 1.0}).pass);
}

TEST(svg_diff, relative_and_absolute_commands_are_the_same_geometry) {
  const SvgGeometry a = parse(R"S(<path d="M 10 10 L 30 10 H 50 V 40 C 60 40 70 50 70 60 S 80 80 90 80 Q 95 70 90 60 T 80 40 Z"/>)S");
  const SvgGeometry b = parse(R"S(<path d="m10,10 l20,0 h20 v30 c10,0 20,10 20,20 s10,20 20,20 q5-10 0-20 t-10-20 z"/>)S");
  ASSERT_EQ(a.polylines.size(), 1u);
  ASSERT_EQ(b.polylines.size(), 1u);
  ASSERT_EQ(a.polylines[0].size(), b.polylines[0].size());
  for (size_t i = 0; i < a.polylines[0].size(); ++i)
    EXPECT_LT(glm::length(a.polylines[0][i] - b.polylines[0][i]), 1e-9);
  const DiffResult d = diff_geometry(a, b, {0.01});
  EXPECT_DOUBLE_EQ(d.precision, 1.0);
  EXPECT_DOUBLE_EQ(d.recall, 1.0);
  // Closed: ends where it started.
  EXPECT_EQ(a.polylines[0].back(), glm::dvec2(10, 10));
}

TEST(svg_diff, curves_are_flattened_within_tolerance) {
  // A quarter circle of radius 50 as one cubic (max radial error of that cubic is 0.027%).
  const SvgGeometry a = parse(R"S(<path d="M 50 0 C 50 27.614 27.614 50 0 50"/>)S");
  ASSERT_EQ(a.polylines.size(), 1u);
  EXPECT_GT(a.polylines[0].size(), 10u);
  for (glm::dvec2 p : a.polylines[0]) EXPECT_NEAR(glm::length(p), 50.0, 0.03);
}

TEST(svg_diff, transforms_compose_and_use_instantiates_symbols) {
  const SvgGeometry a = parse(R"S(<defs><symbol id="s"><path d="M 0 0 L 10 0"/></symbol>
    <path id="p" d="M 0 0 L 0 10"/></defs>
    <g transform="translate(10 20) scale(2)"><use xlink:href="#s" x="1" y="1"/></g>
    <use xlink:href="#p" transform="matrix(1 0 0 1 5 5)"/>
    <line x1="0" y1="0" x2="10" y2="0" transform="rotate(90)"/>)S");
  ASSERT_EQ(a.polylines.size(), 3u);
  EXPECT_LT(glm::length(a.polylines[0][0] - glm::dvec2(12, 22)), 1e-12);
  EXPECT_LT(glm::length(a.polylines[0][1] - glm::dvec2(32, 22)), 1e-12);
  EXPECT_LT(glm::length(a.polylines[1][1] - glm::dvec2(5, 15)), 1e-12);
  EXPECT_LT(glm::length(a.polylines[2][1] - glm::dvec2(0, 10)), 1e-12);
}

TEST(svg_diff, bad_input_is_an_input_error) {
  EXPECT_THROW(parse(R"S(<path d="M 0 0 A 5 5 0 0 1 10 10"/>)S"), InputError);  // arcs rejected
  EXPECT_THROW(parse(R"S(<path d="M 0 0 L nan 1"/>)S"), InputError);
  EXPECT_THROW(parse_svg_geometry("<svg><path", "x.svg"), InputError);
  EXPECT_THROW(parse_svg_geometry("<html/>", "x.svg"), InputError);
  EXPECT_THROW(read_svg_geometry("/nonexistent/x.svg"), InputError);
}

TEST(svg_diff, empty_against_nonempty_has_zero_recall) {
  const DiffResult d = diff_geometry(parse(""), parse(kDrawing), {1.0});
  EXPECT_DOUBLE_EQ(d.precision, 1.0);
  EXPECT_DOUBLE_EQ(d.recall, 0.0);
  EXPECT_FALSE(d.pass);
  EXPECT_TRUE(std::isinf(d.hausdorff));
}

TEST(svg_diff, reads_inklines_own_cairo_output) {
  Frame f;
  f.width = f.height = 64;
  Layer layer = make_layer(LayerKind::Lines, "lines");
  Stroke s1;
  s1.points = {{1.25, 2.5}, {40.125, 30}, {60, 5}};
  Stroke s2;
  s2.points = {{10, 50}, {20, 60}, {30, 50}, {40, 60}};
  s2.cubic = true;
  Stroke s3;
  s3.points = {{5, 5}, {15, 5}, {15, 15}};
  s3.closed = true;
  s3.paint = Paint::Fill;
  layer.strokes = {s1, s2, s3};
  f.layers.push_back(layer);
  const std::string path = (temp_dir() / "own.svg").string();
  write_frame(f, path);
  const SvgGeometry g = read_svg_geometry(path);
  ASSERT_EQ(g.paths, 3u);
  // The polyline reads back within Cairo's coordinate rounding.
  const SvgGeometry ref = parse(R"S(<path d="M 1.25 2.5 L 40.125 30 L 60 5"/>
    <path d="M 10 50 C 20 60 30 50 40 60"/><path d="M 5 5 L 15 5 L 15 15 Z"/>)S");
  const DiffResult d = diff_geometry(g, ref, {0.01});
  EXPECT_DOUBLE_EQ(d.precision, 1.0);
  EXPECT_DOUBLE_EQ(d.recall, 1.0);
}

TEST(svg_diff, cli_exit_codes) {
  const std::string a = write("a.svg", svg(kDrawing));
  const std::string b = write("b.svg", svg(std::string("<g transform=\"translate(2,0)\">") + kDrawing + "</g>"));
  const std::string bad = write("bad-input.xml", "<svg><path d=");  // not well-formed XML
  EXPECT_EQ(run("diff " + a + " " + a), 0);
  EXPECT_EQ(run("diff " + a + " " + a + " --tol 0 --min 1"), 0);
  EXPECT_EQ(run("diff " + a + " " + b + " --tol 0"), 1);
  EXPECT_EQ(run("diff " + a + " " + a + " --tol -1"), 2);
  EXPECT_EQ(run("diff " + a + " " + b + " --tol 1"), 1);
  EXPECT_EQ(run("diff " + a + " " + b + " --tol 3"), 0);
  EXPECT_EQ(run("diff " + a + " " + b + " --tol 1 --min 0.2 --json"), 0);
  EXPECT_EQ(run("diff " + a + " " + bad), 2);
  EXPECT_EQ(run("diff " + a + " /nonexistent.svg"), 2);
  EXPECT_EQ(run("diff " + a), 2);
}

// --layer: only what lies inside a <g> whose id contains the name (an inkline layer, or an
// Inkscape layer keeping the name in its id); a file without one is refused.
TEST(svg_diff, layer_keeps_one_group) {
  const std::string s = svg(
      "<g id=\"hidden\"><path d=\"M 0 0 L 10 0\"/><g><line x1=\"0\" y1=\"5\" x2=\"0\" y2=\"9\"/></g></g>"
      "<g id=\"layer-lines\" inkscape:label=\"lines\"><path d=\"M 0 20 L 30 20\"/></g>"
      "<path d=\"M 0 40 L 1 40\"/>");
  EXPECT_EQ(parse_svg_geometry(s, "a.svg").polylines.size(), 4u);
  SvgReadOptions opt;
  opt.layer = "hidden";
  const SvgGeometry h = parse_svg_geometry(s, "a.svg", opt);
  EXPECT_EQ(h.polylines.size(), 2u);
  EXPECT_EQ(h.paths, 2u);
  opt.layer = "lines";
  const SvgGeometry l = parse_svg_geometry(s, "a.svg", opt);
  ASSERT_EQ(l.polylines.size(), 1u);
  EXPECT_EQ(l.polylines[0][1], glm::dvec2(30, 20));
  opt.layer = "hatching";
  EXPECT_THROW(parse_svg_geometry(s, "a.svg", opt), InputError);
}
