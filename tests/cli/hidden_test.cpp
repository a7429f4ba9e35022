// --hidden as a user runs it: a cube's front view has no hidden lines, its iso view exactly
// the three hidden edges; the fandisk's hidden layer from the ID image and from exact
// visibility agree (inkline diff --tol 1 --layer hidden); bad values are refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "support/cli.h"
#include "support/scenes.h"

namespace fs = std::filesystem;

namespace {

using inkline::test::run_inkline;

const std::string kFandisk = INKLINE_SOURCE_DIR "/samples/meshes/fandisk.off";

// A unit cube, 12 triangles, faces wound outwards.
void write_cube(const std::string& path) {
  std::ofstream(path) << "OFF\n8 12 0\n"
                         "-0.5 -0.5 -0.5\n0.5 -0.5 -0.5\n0.5 0.5 -0.5\n-0.5 0.5 -0.5\n"
                         "-0.5 -0.5 0.5\n0.5 -0.5 0.5\n0.5 0.5 0.5\n-0.5 0.5 0.5\n"
                         "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n"
                         "3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n";
}

void write_scene(const std::string& path, const std::string& eye) {
  std::ofstream(path) << "<inkline version=\"1\">\n<mesh file=\"cube.off\"/>\n"
                         "<camera projection=\"orthographic\" eye=\"" << eye
                      << "\" target=\"0,0,0\" up=\"0,0,1\" height=\"2\"/>\n"
                         "<lines hidden=\"true\"/>\n<output size=\"400x400\"/>\n</inkline>\n";
}

// The d attributes of the paths inside the layer <g … id="hidden">.
std::vector<std::string> hidden_paths(const std::string& svg_file) {
  const std::string s = inkline::test::slurp(svg_file);
  const size_t at = s.find(" id=\"hidden\">");
  if (at == std::string::npos) return {};
  const std::string g = s.substr(at, s.find("</g>", at) - at);
  std::vector<std::string> out;
  const std::regex d(" d=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(g.begin(), g.end(), d); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

class CliHidden : public ::testing::TestWithParam<std::string> {};

TEST_P(CliHidden, cube_front_and_iso) {
  const std::string dir = inkline::test::fresh_dir("hidden-cube-" + GetParam());
  write_cube(dir + "/cube.off");
  write_scene(dir + "/front.xml", "0,-3,0");
  write_scene(dir + "/iso.xml", "3,-3,3");
  for (const char* view : {"front", "iso"}) {
    const auto r = run_inkline(std::string("render ") + view + ".xml --visibility " + GetParam() + " -o " +
                                   view + ".svg -q", dir);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  EXPECT_TRUE(hidden_paths(dir + "/front.svg").empty());
  const std::vector<std::string> iso = hidden_paths(dir + "/iso.svg");
  ASSERT_EQ(iso.size(), 3u);
  for (const std::string& d : iso) EXPECT_EQ(std::count(d.begin(), d.end(), 'L'), 1) << d;  // one edge each
  EXPECT_NE(inkline::test::slurp(dir + "/iso.svg").find("stroke-dasharray"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(modes, CliHidden, ::testing::Values("id", "exact"));

TEST(cli_hidden, fandisk_id_and_exact_agree) {
  if (!fs::exists(kFandisk)) GTEST_SKIP() << "samples/fetch-meshes.sh";
  const std::string dir = inkline::test::fresh_dir("hidden-fandisk");
  for (const char* mode : {"id", "exact"}) {
    const auto r = run_inkline("render '" + kFandisk + "' --hidden --visibility " + mode + " -o " + mode + ".svg -q", dir);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_GT(hidden_paths(dir + "/" + mode + ".svg").size(), 10u);
  }
  const auto d = run_inkline("diff id.svg exact.svg --tol 1 --layer hidden", dir);
  EXPECT_EQ(d.code, 0) << d.output;
  // The visible lines' layers are there to compare too.
  const auto lines = run_inkline("diff id.svg exact.svg --tol 1 --layer silhouette", dir);
  EXPECT_NE(lines.code, 2) << lines.output;
}

// Bad values: exit 2, one line naming the option and the problem, nothing written.
TEST(cli_hidden, bad_values) {
  const std::string dir = inkline::test::fresh_dir("hidden-bad");
  write_cube(dir + "/cube.off");
  std::ofstream(dir + "/a.xml") << "<inkline version=\"1\"><mesh file=\"cube.off\"/><lines hidden=\"yes\"/></inkline>\n";
  std::ofstream(dir + "/b.xml")
      << "<inkline version=\"1\"><mesh file=\"cube.off\"/><lines hidden=\"true\" hidden-style=\"nope\"/></inkline>\n";
  for (const auto& [args, words] : std::vector<std::pair<std::string, std::string>>{
           {"render a.xml -o a.svg", "'hidden'"},
           {"render b.xml -o b.svg", "'hidden-style' names an unknown style 'nope'"},
           {"render cube.off --hidden=1 -o c.svg", "--hidden"}}) {
    const auto r = run_inkline(args, dir);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.output.find(words), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".svg") << e.path();
  ASSERT_EQ(run_inkline("render cube.off --hidden -o ok.svg -q", dir).code, 0);
  for (const std::string layer : {"''", "nolayer"}) {
    const auto r = run_inkline("diff ok.svg ok.svg --layer " + layer, dir);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("layer"), std::string::npos) << r.output;
  }
  EXPECT_EQ(run_inkline("diff ok.svg ok.svg --layer hidden", dir).code, 0);
}

}  // namespace
