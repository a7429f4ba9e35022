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

// A sequence on two threads or more: each frame is finished (linked, hatched) on a helper
// thread while the next is drawn and the one before written (docs/pipeline.md, "Sequences on
// two cores"). The frames carry state both ways here (dash phases, hatch strokes), and every
// file is the one-thread run's: each frame's SVG, the animated SVG and the PDF of pages.
TEST(threads, a_sequence_drawn_ahead_writes_the_same_files_as_one_thread) {
  if (!fs::exists(kMeshes + "triceratops.off")) GTEST_SKIP() << "run ./setup.sh build";
  const std::string dir = inkline::test::fresh_dir("threads-sequence");
  const std::string args = "render '" + kMeshes + "triceratops.off' --fit --size 320x240 --hatch --style dashed "
                           "--frames 1-5 --turntable 20 -q";
  for (const std::string n : {"1", "2"}) {
    const inkline::test::CommandRun r = inkline::test::run_inkline(
        args + " --threads " + n + " -o " + n + "/f-####.svg -o " + n + "/all.pdf --animate -o " + n +
            "/all.svg --stats " + n + "/stats.json",
        dir);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  for (const std::string f : {"f-0001.svg", "f-0003.svg", "f-0005.svg", "all.pdf", "all.svg"}) {
    const std::string one = slurp(dir + "/1/" + f);
    ASSERT_GT(one.size(), 1000u) << f;
    EXPECT_TRUE(slurp(dir + "/2/" + f) == one) << f << " of --threads 2 differs from --threads 1";
  }
  EXPECT_NE(slurp(dir + "/1/stats.json").find("\"pipelined\": 0"), std::string::npos);
  EXPECT_NE(slurp(dir + "/2/stats.json").find("\"pipelined\": 1"), std::string::npos);
}

// Randomized detection starts each frame from the silhouette the frame before found, so its
// frames are drawn in turn (draws_ahead), on any thread count alike.
TEST(threads, randomized_detection_is_not_drawn_ahead) {
  if (!fs::exists(kMeshes + "triceratops.off")) GTEST_SKIP() << "run ./setup.sh build";
  const std::string dir = inkline::test::fresh_dir("threads-random");
  const std::string args =
      "render '" + kMeshes + "triceratops.off' --fit --size 256x256 --detect random --frames 1-3 --turntable 10 -q";
  for (const std::string n : {"1", "2"})
    ASSERT_EQ(inkline::test::run_inkline(args + " --threads " + n + " -o " + n + "/f-####.svg --stats " + n + ".json",
                                         dir)
                  .code,
              0);
  EXPECT_TRUE(slurp(dir + "/2/f-0003.svg") == slurp(dir + "/1/f-0003.svg"));
  EXPECT_NE(slurp(dir + "/2.json").find("\"pipelined\": 0"), std::string::npos);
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
