// Same inputs → byte-identical SVG with hatching (inkline render --hatch, run twice).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/scenes.h"

namespace inkline {
namespace {


TEST(hatch_cli, same_inputs_give_byte_identical_svg) {
  const std::string mesh = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/triceratops.off";
  if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "triceratops.off missing";
  const std::string dir = test::fresh_dir("hatch-cli");
  for (const char* name : {"a", "b"}) {
    const std::string cmd = std::string(INKLINE_BINARY) + " render " + mesh +
                            " --size 320x240 --hatch --light 1,-1,2 --hatch-density 1.5 -q -o " + dir +
                            "/" + name + ".svg";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const std::string a = inkline::test::slurp(dir + "/a.svg"), b = inkline::test::slurp(dir + "/b.svg");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, b);
}

TEST(hatch_cli, bad_hatch_options_are_rejected) {
  const std::string base = std::string(INKLINE_BINARY) + " render x.off -q ";
  for (const char* bad : {"--hatch-density 0", "--hatch-steps 2.5", "--light 0,0,0", "--hatch-tolerance 300"})
    EXPECT_EQ(WEXITSTATUS(std::system((base + bad + " 2>/dev/null").c_str())), 2) << bad;
}

}  // namespace
}  // namespace inkline
