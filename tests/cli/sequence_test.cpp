// Sequences as a user renders them (issue "Animation"): a file per frame, one PDF of pages,
// one SVG that a browser plays, --orbit drawing --turntable's lines, byte-identical reruns,
// frames that fail, and --resume after a kill.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

#include <pugixml.hpp>

#include "support/browser.h"
#include "support/cli.h"
#include "support/scenes.h"

namespace fs = std::filesystem;
using namespace inkline;
using test::run_inkline;
using test::slurp;

namespace {

const std::string kTriceratops = INKLINE_SOURCE_DIR "/samples/meshes/triceratops.off";

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string frame_name(const std::string& prefix, int k, const std::string& ext) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d", k);
  return prefix + buf + ext;
}

}  // namespace

TEST(sequence, a_file_per_frame_and_byte_identical_reruns) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("seq-files");
  const std::string args = "render '" + kTriceratops + "' --frames 1-12 --turntable 360 --size 256x256 ";
  ASSERT_EQ(run_inkline(args + "-o a/t-####.svg --stats a.json -q", dir).code, 0);
  ASSERT_EQ(run_inkline(args + "-o b/t-####.svg -q", dir).code, 0);
  const std::vector<std::string> a = files_in(dir + "/a");
  ASSERT_EQ(a.size(), 12u);
  EXPECT_EQ(a.front(), "t-0001.svg");
  EXPECT_EQ(a.back(), "t-0012.svg");
  EXPECT_EQ(a, files_in(dir + "/b"));
  for (const std::string& f : a) EXPECT_EQ(slurp(dir + "/a/" + f), slurp(dir + "/b/" + f)) << f;
  EXPECT_NE(slurp(dir + "/a/t-0001.svg"), slurp(dir + "/a/t-0004.svg"));  // it turns
  // --stats: a frames entry per frame, with its number, ms and counts, and the sequence.
  const std::string json = slurp(dir + "/a.json");
  EXPECT_EQ(std::count(json.begin(), json.end(), '\n'), 12 + 3) << json.substr(0, 300);
  for (int k : {1, 7, 12}) EXPECT_NE(json.find("{\"frame\": " + std::to_string(k) + ", \"ms\": {\"pose\""), std::string::npos) << k;
  for (const char* key : {"\"sequence\": {\"frames\": 12", "\"total_ms\"", "\"fps\"", "\"fps_without_writing\"", "\"counts\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

TEST(sequence, orbit_and_turntable_draw_the_same_lines) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("seq-orbit");
  const std::string args = "render '" + kTriceratops + "' --frames 1-6 -q ";
  ASSERT_EQ(run_inkline(args + "--turntable 90 -o turn-####.svg", dir).code, 0);
  ASSERT_EQ(run_inkline(args + "--orbit 90 -o orbit-####.svg", dir).code, 0);
  for (int k = 1; k <= 6; ++k) {
    const test::CommandRun d = run_inkline("diff " + frame_name("turn-", k, ".svg") + " " +
                                               frame_name("orbit-", k, ".svg") + " --tol 0.01 --json", dir);
    EXPECT_EQ(d.code, 0) << "frame " << k << ": " << d.output;
  }
  EXPECT_NE(slurp(dir + "/turn-0001.svg"), slurp(dir + "/turn-0004.svg"));
}

TEST(sequence, one_pdf_has_a_page_per_frame_of_the_still_size) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  if (!fs::exists("/usr/bin/pdfinfo")) GTEST_SKIP() << "pdfinfo is not installed: ./setup.sh test installs it";
  const std::string dir = test::fresh_dir("seq-pdf");
  ASSERT_EQ(run_inkline("render '" + kTriceratops + "' --frames 1-5 --turntable 360 --size 320x240 -q -o anim.pdf", dir).code, 0);
  ASSERT_EQ(run_inkline("render '" + kTriceratops + "' --size 320x240 -q -o still.pdf", dir).code, 0);
  const std::string pages = test::run_shell("pdfinfo '" + dir + "/anim.pdf'").output;
  EXPECT_TRUE(std::regex_search(pages, std::regex(R"(Pages:\s+5\n)"))) << pages;
  const std::string all = test::run_shell("pdfinfo -f 1 -l 5 '" + dir + "/anim.pdf'").output;
  const std::string still = test::run_shell("pdfinfo '" + dir + "/still.pdf'").output;
  const std::smatch m = [&] {
    std::smatch r;
    std::regex_search(still, r, std::regex(R"(Page size:\s+(.*))"));
    return r;
  }();
  ASSERT_FALSE(m.empty()) << still;
  const std::regex page(R"(Page\s+\d+\s+size:\s+(.*))");
  int n = 0;
  for (auto it = std::sregex_iterator(all.begin(), all.end(), page); it != std::sregex_iterator(); ++it, ++n)
    EXPECT_EQ((*it)[1].str(), m[1].str());
  EXPECT_EQ(n, 5) << all;
}

// The animated SVG in a browser: two instants a frame period apart show different frames,
// each the PNG inkline writes for that frame (as in tests/export/animated_svg_browser_test).
TEST(sequence, animated_svg_plays_each_frame_in_a_browser) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  if (!fs::exists(test::kChromium)) GTEST_SKIP() << "chromium is not installed: ./setup.sh test installs it";
  const std::string dir = test::fresh_dir("seq-animate");
  const double fps = 4.0;
  const test::CommandRun r = run_inkline("render '" + kTriceratops +
                                             "' --frames 1-4 --turntable 360 --fps 4 --size 240x200 --animate -q "
                                             "-o anim.svg -o f-####.png", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((dir + "/anim.svg").c_str()));
  EXPECT_EQ(doc.select_nodes("//*[starts-with(@id, 'frame-') and not(contains(substring-after(@id, 'frame-'), '-'))]").size(), 4u);
  std::vector<test::Image> shot, png;
  for (int k = 0; k < 2; ++k) {
    png.push_back(test::read_png(dir + "/" + frame_name("f-", k + 1, ".png")));
    shot.push_back(test::screenshot(dir, "anim.svg", 240, 200, (k + 0.5) / fps, k));
    ASSERT_EQ(shot[k].width, 240);
    ASSERT_TRUE(shot[k].rgb[0] == 255 && shot[k].rgb[1] == 255) << "the page's script did not run: " << dir;
  }
  EXPECT_GT(test::mean_abs_diff(shot[0], shot[1]), test::kSameFrameMeanDiff);
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT(test::mean_abs_diff(shot[k], png[k]), test::kSameFrameMeanDiff) << "frame " << k + 1;
    EXPECT_GT(test::mean_abs_diff(shot[k], png[1 - k]), test::kSameFrameMeanDiff) << "frame " << k + 1;
  }
}

TEST(sequence, outputs_that_cannot_hold_a_sequence_are_refused) {
  const std::string dir = test::fresh_dir("seq-refused");
  for (const auto& [args, words] : std::vector<std::pair<std::string, std::string>>{
           {"--frames 1-3 -o x.svg", "add #### to the name"},
           {"--frames 1-3 -o x.png", "add #### to the name"},
           {"--turntable 90 -o x-####.svg", "no frames"},
           {"--frames 5-3 -o x-####.svg", "before the first"},
           {"--frames 1-3 --fps 0 -o x-####.svg", "--fps"}}) {
    const test::CommandRun r = run_inkline("render '" + kTriceratops + "' " + args, dir);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << args << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_TRUE(files_in(dir).empty());
}

// A frame that fails stops the run with exit 2 and a message naming it; the frames written
// before it stay, complete (each the same as when rendered alone). On one thread, and on two,
// where frame 3 is drawn while frame 2 is finished on the helper thread: frame 2 is still
// written first, as one thread writes it.
TEST(sequence, a_failing_frame_stops_the_run_and_keeps_the_frames_before) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("seq-fails");
  std::ofstream(dir + "/s.xml") << "<inkline>\n<mesh file=\"" << kTriceratops << "\" fit=\"true\"/>\n"
                                << "<camera eye=\"2,0,0\" target=\"0,0,0\" up=\"0,0,1\"/>\n"
                                << "<animation frames=\"1-5\" interpolation=\"linear\">\n"
                                << "  <camera-key frame=\"1\" eye=\"2,0,0\"/>\n"
                                << "  <camera-key frame=\"5\" eye=\"-2,0,0\"/>\n"  // at frame 3 the eye is the target
                                << "</animation>\n</inkline>\n";
  ASSERT_EQ(run_inkline("render s.xml -q --frames 2 -o alone.svg", dir).code, 0);
  for (const std::string threads : {"1", "2"}) {
    const std::string out = "out" + threads;
    const test::CommandRun r = run_inkline("render s.xml -q --threads " + threads + " -o " + out + "/f-####.svg", dir);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("s.xml: frame 3: the camera: the eye is at the target"), std::string::npos) << r.output;
    EXPECT_EQ(files_in(dir + "/" + out), (std::vector<std::string>{"f-0001.svg", "f-0002.svg"})) << threads;
    EXPECT_EQ(slurp(dir + "/" + out + "/f-0002.svg"), slurp(dir + "/alone.svg")) << threads;
  }
}

// The issue's check: kill a 60-frame render at a random moment, resume, and every frame is
// byte-identical to an uninterrupted run's; no temporary file is left behind.
TEST(sequence, resume_after_a_kill_gives_the_uninterrupted_frames) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("seq-resume");
  const std::string args = "render '" + kTriceratops + "' --frames 1-60 --turntable 360 --size 384x384 -q ";
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_inkline(args + "-o whole/f-####.svg", dir).code, 0);
  const double whole_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<std::string> frames = files_in(dir + "/whole");
  ASSERT_EQ(frames.size(), 60u);
  std::mt19937 rng(20261215);  // seeded: the moments are random, the test repeatable
  std::uniform_real_distribution<double> moment(0.15, 0.85);
  for (int trial = 0; trial < 3; ++trial) {
    const std::string out = "cut" + std::to_string(trial);
    char kill_after[32];
    std::snprintf(kill_after, sizeof kill_after, "%.3f", moment(rng) * whole_s);
    const test::CommandRun killed =
        test::run_shell("cd '" + dir + "' && timeout -s KILL " + kill_after + " '" INKLINE_BINARY "' " + args +
                        "-o " + out + "/f-####.svg 2>&1");
    const size_t before = fs::exists(dir + "/" + out) ? files_in(dir + "/" + out).size() : 0;
    const test::CommandRun resumed = run_inkline(args + "--resume -o " + out + "/f-####.svg", dir);
    ASSERT_EQ(resumed.code, 0) << resumed.output;
    EXPECT_EQ(files_in(dir + "/" + out), frames) << "killed after " << kill_after << " s (" << before << " files then)";
    for (const std::string& f : frames) EXPECT_EQ(slurp(dir + "/" + out + "/" + f), slurp(dir + "/whole/" + f)) << f;
  }
  // Resuming a complete run writes nothing.
  const auto written = fs::last_write_time(dir + "/whole/f-0030.svg");
  const test::CommandRun again = run_inkline(args + "--resume -o whole/f-####.svg --stats s.json", dir);
  ASSERT_EQ(again.code, 0);
  EXPECT_EQ(fs::last_write_time(dir + "/whole/f-0030.svg"), written);
  EXPECT_NE(slurp(dir + "/s.json").find("\"sequence\": {\"frames\": 0"), std::string::npos);
}

// A stale temporary left by a killed run is removed by --resume; a file of this run's own
// name pattern that is not a temporary is not.
TEST(sequence, resume_removes_stale_temporaries) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("seq-stale");
  fs::create_directories(dir + "/out");
  std::ofstream(dir + "/out/f-0002.svg.tmp-999999") << "half a file";
  std::ofstream(dir + "/out/f-0002.svg.tmp-notes") << "not ours";
  ASSERT_EQ(run_inkline("render '" + kTriceratops + "' --frames 1-3 --resume -q -o out/f-####.svg", dir).code, 0);
  EXPECT_EQ(files_in(dir + "/out"),
            (std::vector<std::string>{"f-0001.svg", "f-0002.svg", "f-0002.svg.tmp-notes", "f-0003.svg"}));
}

// `inkline` alone: the default scene's still, a hatched ink still and a 48-frame turntable.
TEST(sequence, first_run_writes_the_still_the_hatched_still_and_the_turntable) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("seq-first-run");
  const test::CommandRun r = run_inkline("", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"triceratops.svg", "triceratops.pdf", "triceratops.png", "triceratops-ink-hatched.svg",
                        "triceratops-ink-hatched.png", "triceratops-turntable.svg"}) {
    EXPECT_TRUE(fs::exists(dir + "/inkline-out/" + f)) << f;
    EXPECT_NE(r.output.find(std::string("inkline-out/") + f), std::string::npos) << "says where: " << f;
  }
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((dir + "/inkline-out/triceratops-turntable.svg").c_str()));
  EXPECT_EQ(doc.select_nodes("//*[starts-with(@id, 'frame-') and not(contains(substring-after(@id, 'frame-'), '-'))]").size(), 48u);
}
