// The inkline program as a user runs it: the issue's command, determinism, and bad input
// (one clear message naming the file, exit code 2, no output file, nothing overwritten).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <pugixml.hpp>

#include "support/cli.h"
#include "support/scenes.h"

namespace fs = std::filesystem;

namespace {

using CliRun = inkline::test::CommandRun;
CliRun run(const std::string& args, const std::string& cwd) { return inkline::test::run_inkline(args, cwd); }


void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

const std::string kTriceratops = INKLINE_SOURCE_DIR "/samples/meshes/triceratops.off";
const std::string kIssueCommand =
    "render '" + kTriceratops +
    "' --fit --size 512x512 --eye 2.5,-2.5,1.8 --target 0,0,0 --up 0,0,1 --fov 35 "
    "-o t.svg -o t.pdf -o t.png --stats t.json";

bool no_files_but(const std::string& dir, const std::vector<std::string>& allowed) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) return false;
  }
  return true;
}

}  // namespace

TEST(cli, issue_command_writes_svg_pdf_png_and_stats) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = inkline::test::fresh_dir("cli-issue");
  const CliRun r = run(kIssueCommand, dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"t.svg", "t.pdf", "t.png", "t.json"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
    EXPECT_NE(r.output.find(f), std::string::npos) << "the paths written are printed";
  }
  // SVG in px, viewBox matching the image-space convention, one path per segment.
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((dir + "/t.svg").c_str()));
  const pugi::xml_node svg = doc.child("svg");
  EXPECT_STREQ(svg.attribute("width").value(), "512px");
  EXPECT_STREQ(svg.attribute("height").value(), "512px");
  EXPECT_STREQ(svg.attribute("viewBox").value(), "0 0 512 512");
  size_t paths = 0;
  for (auto p : doc.select_nodes("//path")) paths += p.node().attribute("d") ? 1 : 0;
  // One SVG path per linked path, as the stats count them.
  const std::string json = inkline::test::slurp(dir + "/t.json");
  const size_t at = json.find("\"paths\": ");
  ASSERT_NE(at, std::string::npos) << json;
  EXPECT_EQ(paths, std::stoul(json.substr(at + 9)));
  EXPECT_GT(paths, 50u);
  EXPECT_EQ(inkline::test::slurp(dir + "/t.pdf").rfind("%PDF-", 0), 0u);
  EXPECT_EQ(inkline::test::slurp(dir + "/t.png").substr(1, 3), "PNG");
  // The stats have the documented shape.
  for (const char* key : {"\"frames\"", "\"frame\": 1", "\"load\"", "\"detect\"", "\"id_image\"",
                          "\"visibility\"", "\"export\"", "\"total\"", "\"faces\": 5660",
                          "\"edges\": 8490", "\"silhouette_edges\": 771", "\"border_edges\": 0",
                          "\"crease_edges\": 117", "\"edges_in_L\"", "\"segments\"",
                          "\"faces_dropped\": {\"degenerate\": 0, \"non_manifold\": 0, \"bad_index\": 0, "
                          "\"too_few_corners\": 0, \"repeated_vertex\": 0}"})
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
}

TEST(cli, same_inputs_give_byte_identical_files) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string a = inkline::test::fresh_dir("cli-det-a"), b = inkline::test::fresh_dir("cli-det-b");
  ASSERT_EQ(run(kIssueCommand, a).code, 0);
  ASSERT_EQ(run(kIssueCommand, b).code, 0);
  for (const char* f : {"t.svg", "t.pdf", "t.png"})
    EXPECT_TRUE(inkline::test::slurp(a + "/" + f) == inkline::test::slurp(b + "/" + f)) << f << " differs between runs";
}

TEST(cli, help_and_version) {
  const std::string dir = inkline::test::fresh_dir("cli-help");
  CliRun r = run("--help", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("inkline render"), std::string::npos);
  r = run("render --help", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("--id-scale"), std::string::npos);
  EXPECT_EQ(run("--version", dir).code, 0);
}

// inkline settings lists every setting; --markdown prints the docs' tables.
TEST(cli, settings_lists_every_setting) {
  const std::string dir = inkline::test::fresh_dir("cli-settings");
  CliRun r = run("settings", dir);
  EXPECT_EQ(r.code, 0);
  for (const char* s : {"camera.fov", "--fov", "link.angle", "--link-angle", "hatch.steps", "--visibility"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
  r = run("settings --markdown", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("<!-- settings:camera -->\n| attribute | type | default | meaning |"), std::string::npos);
  EXPECT_EQ(run("settings --bogus", dir).code, 2);
}

// Each bad input: exit 2, one line naming the file and the problem, no output file, and a
// file that was already there is left as it was.
struct BadCase {
  const char* name;
  const char* file;      // written into the test folder
  const char* content;
  const char* args;      // after "render"
  const char* expected;  // part of the message
};

class cli_bad_input : public testing::TestWithParam<BadCase> {};

TEST_P(cli_bad_input, clear_message_exit_2_no_output) {
  const BadCase& c = GetParam();
  const std::string dir = inkline::test::fresh_dir(std::string("cli-bad-") + c.name);
  if (*c.file) write(dir + "/" + c.file, c.content);
  write(dir + "/out.svg", "old");  // what the user had
  const CliRun r = run(std::string("render ") + c.args, dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("inkline: "), std::string::npos) << r.output;
  if (*c.file) {
    EXPECT_NE(r.output.find(c.file), std::string::npos) << "names the file: " << r.output;
  }
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  EXPECT_EQ(inkline::test::slurp(dir + "/out.svg"), "old");
  EXPECT_TRUE(no_files_but(dir, {c.file, "out.svg"})) << "no partial output";
}

INSTANTIATE_TEST_SUITE_P(
    cases, cli_bad_input,
    testing::Values(
        BadCase{"nan", "nan.off", "OFF\n3 1 0\n0 0 0\nnan 1 0\n0 0 1\n3 0 1 2\n",
                "nan.off -o out.svg -o out.png", "non-finite"},
        BadCase{"empty", "empty.off", "", "empty.off -o out.svg", "empty.off"},
        BadCase{"truncated", "cut.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n",
                "cut.off -o out.svg", "truncated"},
        BadCase{"missing", "", "", "nowhere.off -o out.svg", "nowhere.off"},
        BadCase{"scene_attr", "s.xml",
                "<inkline>\n  <mesh file=\"m.off\" fit=\"true\" colour=\"red\"/>\n</inkline>\n",
                "s.xml -o out.svg", "colour"},
        BadCase{"bad_format", "", "", "x.off -o out.bmp", "out.bmp"},
        BadCase{"bad_option", "", "", "x.off --fov 200 -o out.svg", "--fov"}),
    [](const testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

// Faces the loader drops are counted by reason under counts.faces_dropped.
TEST(cli, stats_count_the_faces_dropped) {
  const std::string dir = inkline::test::fresh_dir("cli-dropped");
  write(dir + "/m.off",
        "OFF\n5 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n2 2 2\n"
        "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"  // a tetrahedron
        "3 0 1 9\n3 0 -1 2\n2 0 1\n3 4 4 0\n");
  const CliRun r = run("render m.off --visibility exact -q -o m.svg --stats m.json", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, "") << "nothing of OpenMesh's on the terminal";
  const std::string json = inkline::test::slurp(dir + "/m.json");
  const std::string dropped =
      "\"faces_dropped\": {\"degenerate\": 0, \"non_manifold\": 0, \"bad_index\": 2, "
      "\"too_few_corners\": 1, \"repeated_vertex\": 1}";
  EXPECT_NE(json.find(dropped), std::string::npos) << json;
  // Every frame of a sequence counts them too.
  const CliRun seq = run("render m.off --visibility exact --frames 1-2 --turntable 90 -q -o m-####.svg --stats s.json", dir);
  ASSERT_EQ(seq.code, 0) << seq.output;
  const std::string sj = inkline::test::slurp(dir + "/s.json");
  const size_t first = sj.find(dropped);
  ASSERT_NE(first, std::string::npos) << sj;
  EXPECT_NE(sj.find(dropped, first + 1), std::string::npos) << sj;
}

// The output folder cannot be made (its parent is a file): exit 2, message names the path,
// and no other output (e.g. a second -o target) is left half-done.
TEST(cli, unwritable_output_folder) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = inkline::test::fresh_dir("cli-unwritable");
  write(dir + "/blocker", "a file, not a folder");
  const CliRun r = run("render '" + kTriceratops + "' -o new/t.png -o blocker/t.svg --stats s.json", dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("blocker/t.svg"), std::string::npos) << r.output;
  EXPECT_TRUE(no_files_but(dir, {"blocker"})) << "all of a frame's files, or none (nor their folders)";
}

// A scene file writes only below the current folder, unless --allow-outside; -o anywhere.
TEST(cli, scene_outputs_stay_in_the_current_folder) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = inkline::test::fresh_dir("cli-outside");
  fs::create_directories(dir + "/work");
  write(dir + "/work/s.xml", "<inkline><mesh file=\"" + kTriceratops + "\"/><output name=\"../up\" formats=\"svg\"/></inkline>");
  CliRun r = run("render s.xml", dir + "/work");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("s.xml: output '../up.svg' lies outside the current folder"), std::string::npos) << r.output;
  EXPECT_TRUE(no_files_but(dir, {"work"}));
  EXPECT_EQ(run("render s.xml -q --allow-outside", dir + "/work").code, 0);
  EXPECT_TRUE(fs::exists(dir + "/up.svg"));
  EXPECT_EQ(run("render s.xml -q -o ../other.svg", dir + "/work").code, 0);  // -o may
  EXPECT_TRUE(fs::exists(dir + "/other.svg"));
}

// The scene line number is part of the message for scene errors.
TEST(cli, scene_errors_name_the_line) {
  const std::string dir = inkline::test::fresh_dir("cli-scene-line");
  write(dir + "/s.xml", "<inkline>\n\n  <camera fov=\"abc\"/>\n</inkline>\n");
  const CliRun r = run("render s.xml -o out.svg", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("s.xml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fov"), std::string::npos) << r.output;
}

// --color-paths: one stroke colour per linked path (here all distinct over the first
// paths), the same file twice; --absorb 0 keeps the parasites, so more paths; a negative
// --absorb is refused.
TEST(cli, color_paths_and_absorb) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = inkline::test::fresh_dir("cli-color-paths");
  const std::string mesh = "render '" + kTriceratops + "' --fit --eye 2.5,-2.5,1.8 ";
  ASSERT_EQ(run(mesh + "--color-paths -o a.svg -o b.svg", dir).code, 0);
  EXPECT_EQ(inkline::test::slurp(dir + "/a.svg"), inkline::test::slurp(dir + "/b.svg"));
  auto strokes = [&](const std::string& file) {
    pugi::xml_document doc;
    EXPECT_TRUE(doc.load_file((dir + "/" + file).c_str()));
    std::vector<std::string> colours;
    for (const pugi::xpath_node& n : doc.select_nodes("//path")) {
      const std::string style = n.node().attribute("style").value();
      const size_t at = style.find("stroke:rgb(");
      if (at != std::string::npos) colours.push_back(style.substr(at, style.find(')', at) - at));
    }
    return colours;
  };
  const std::vector<std::string> coloured = strokes("a.svg");
  ASSERT_GE(coloured.size(), 20u);
  for (size_t i = 1; i < 20; ++i) EXPECT_NE(coloured[i], coloured[i - 1]) << i;
  ASSERT_EQ(run(mesh + "-o plain.svg", dir).code, 0);
  ASSERT_EQ(run(mesh + "--absorb 0 -o kept.svg", dir).code, 0);
  EXPECT_EQ(strokes("plain.svg").size(), coloured.size());
  EXPECT_GT(strokes("kept.svg").size(), coloured.size());
  const CliRun bad = run(mesh + "--absorb -1 -o x.svg", dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("--absorb"), std::string::npos) << bad.output;
}
