// --threads: the stages split their work over threads (core/parallel.h), and what inkline
// writes does not depend on how many ran it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/cli.h"
#include "support/scenes.h"

namespace fs = std::filesystem;

namespace {

const std::string kMeshes = INKLINE_SOURCE_DIR "/samples/meshes/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The files `inkline render ARGS --threads N -o out-N.svg -o out-N.pdf` writes, for each N.
void expect_same_files_for_any_thread_count(const std::string& name, const std::string& args) {
  const std::string dir = inkline::test::fresh_dir("threads-" + name);
  std::string svg1, pdf1;
  for (int n : {1, 2, 3}) {
    const std::string out = "out-" + std::to_string(n);
    const inkline::test::CommandRun r = inkline::test::run_inkline(
        args + " --threads " + std::to_string(n) + " -q -o " + out + ".svg -o " + out + ".pdf", dir);
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string svg = slurp(dir + "/" + out + ".svg"), pdf = slurp(dir + "/" + out + ".pdf");
    ASSERT_GT(svg.size(), 1000u);
    if (n == 1) {
      svg1 = svg, pdf1 = pdf;
      continue;
    }
    EXPECT_TRUE(svg == svg1) << name << ": the SVG of --threads " << n << " differs from --threads 1";
    EXPECT_TRUE(pdf == pdf1) << name << ": the PDF of --threads " << n << " differs from --threads 1";
  }
}

}  // namespace

TEST(threads, exact_visibility_writes_the_same_files_on_any_thread_count) {
  if (!fs::exists(kMeshes + "armadillo.off")) GTEST_SKIP() << "run ./setup.sh build";
  expect_same_files_for_any_thread_count(
      "exact", "render '" + kMeshes + "armadillo.off' --fit --size 1024x1024 --visibility exact");
}

TEST(threads, id_image_visibility_writes_the_same_files_on_any_thread_count) {
  if (!fs::exists(kMeshes + "armadillo.off")) GTEST_SKIP() << "run ./setup.sh build";
  expect_same_files_for_any_thread_count(
      "id", "render '" + kMeshes + "armadillo.off' --fit --size 2048x2048");
}

TEST(threads, hatching_writes_the_same_files_on_any_thread_count) {
  if (!fs::exists(kMeshes + "triceratops.off")) GTEST_SKIP() << "run ./setup.sh build";
  expect_same_files_for_any_thread_count(
      "hatch", "render '" + kMeshes + "triceratops.off' --fit --size 640x480 --hatch");
}

TEST(threads, a_bad_count_is_refused) {
  const std::string dir = inkline::test::fresh_dir("threads-bad");
  for (const char* v : {"-1", "1.5", "abc", "100000"}) {
    const inkline::test::CommandRun r =
        inkline::test::run_inkline(std::string("render x.off --threads ") + v + " -o t.svg", dir);
    EXPECT_EQ(r.code, 2) << v << ": " << r.output;
    EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/t.svg"));
  }
}
