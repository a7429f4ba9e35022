// --accuracy PX as a user gives it: the choice said on stderr and written in the stats, the
// exact mode below 0.1 px, and the options it cannot go with refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/cli.h"
#include "support/scenes.h"

using namespace inkline::test;
namespace fs = std::filesystem;

namespace {

const std::string kTriceratops = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/triceratops.off";

}  // namespace

TEST(accuracy_option, says_what_it_chose_and_why) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = fresh_dir("accuracy_option");
  const CommandRun loose = run_inkline("render " + kTriceratops + " --accuracy 1 -o a.svg --stats a.json", dir);
  ASSERT_EQ(loose.code, 0) << loose.output;
  EXPECT_NE(loose.output.find("inkline: --accuracy 1: id-scale"), std::string::npos) << loose.output;
  const std::string a = slurp(dir + "/a.json");
  EXPECT_NE(a.find("\"accuracy\": {\"requested_px\": 1"), std::string::npos) << a;
  EXPECT_NE(a.find("\"exact\": 0"), std::string::npos);
  EXPECT_NE(a.find("\"candidates\""), std::string::npos);
  EXPECT_NE(a.find("\"id_image\""), std::string::npos);  // drawn with the ID image

  const CommandRun tight = run_inkline("render " + kTriceratops + " --accuracy 0.05 -o b.svg --stats b.json", dir);
  ASSERT_EQ(tight.code, 0) << tight.output;
  EXPECT_NE(tight.output.find("only the exact mode"), std::string::npos) << tight.output;
  const std::string b = slurp(dir + "/b.json");
  EXPECT_NE(b.find("\"exact\": 1"), std::string::npos) << b;
  EXPECT_EQ(b.find("\"id_image\""), std::string::npos);  // no ID image drawn
  EXPECT_NE(b.find("\"candidate_tests\""), std::string::npos);

  const CommandRun quiet = run_inkline("render " + kTriceratops + " --accuracy 1 -q -o c.svg", dir);
  EXPECT_EQ(quiet.code, 0);
  EXPECT_EQ(quiet.output, "");
}

TEST(accuracy_option, refuses_what_it_cannot_go_with) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = fresh_dir("accuracy_refused");
  const CommandRun r = run_inkline("render " + kTriceratops + " --accuracy 0.5 --linking particles -o a.svg", dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'--accuracy' chooses the visibility"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/a.svg"));
  const CommandRun neg = run_inkline("render " + kTriceratops + " --accuracy -1 -o a.svg", dir);
  EXPECT_EQ(neg.code, 2) << neg.output;
}
