// Hostile input, as a careless user or an attacker gives it (docs/reliability.md): each
// case ends fast with exit 2 and one line naming the file and the problem, writes nothing,
// and stays within a time and memory bound for its size (files under 1 kB: 2 s, 256 MB;
// the bounds are generous, and looser under the sanitizers, which slow and grow a run).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "core/limits.h"
#include "support/cli.h"
#include "support/scenes.h"

namespace fs = std::filesystem;

namespace {

constexpr double kSlower = inkline::test::kSanitizerSlowdown;

const char* kTetrahedron = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string scene(const std::string& body) {
  return "<inkline>\n<mesh file=\"tet.off\"/>\n" + body + "\n<output name=\"out\" formats=\"svg\"/>\n</inkline>\n";
}

struct Hostile {
  const char* name;
  std::function<void(const std::string& dir)> make;  // writes the inputs into dir
  std::string args;                                   // after "render"
  std::string names;                                  // the file (or option) the message names
  std::string expect;                                 // part of the message
  double seconds = 2.0;
  long megabytes = 256;
};

void PrintTo(const Hostile& h, std::ostream* os) { *os << h.name; }

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Writes the tetrahedron and a scene file s.xml with body.
std::function<void(const std::string&)> scene_file(const std::string& body) {
  return [body](const std::string& dir) {
    write(dir + "/tet.off", kTetrahedron);
    write(dir + "/s.xml", scene(body));
  };
}

std::function<void(const std::string&)> tetrahedron() {
  return [](const std::string& dir) { write(dir + "/tet.off", kTetrahedron); };
}

std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

class HostileInput : public testing::TestWithParam<Hostile> {};

TEST_P(HostileInput, ends_fast_with_one_line_exit_2_and_nothing_written) {
  const Hostile& h = GetParam();
  const std::string dir = inkline::test::fresh_dir(std::string("hostile-") + h.name);
  h.make(dir);
  const std::set<std::string> inputs = listing(dir);
  const inkline::test::MeasuredRun r =
      inkline::test::run_inkline_measured("render " + h.args, dir, 10.0 * h.seconds * kSlower);
  ASSERT_FALSE(r.killed_late) << "hung: " << r.output;
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(r.output.rfind("inkline: ", 0), 0u) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  EXPECT_NE(r.output.find(h.names), std::string::npos) << "names " << h.names << ": " << r.output;
  EXPECT_NE(r.output.find(h.expect), std::string::npos) << r.output;
  EXPECT_EQ(listing(dir), inputs) << "wrote something";
  EXPECT_LT(r.seconds, h.seconds * kSlower);
  EXPECT_LT(r.max_rss_kb, h.megabytes * 1024 * (kSlower > 1.0 ? 2 : 1));
  std::cout << "    " << r.output.substr(0, r.output.size() - 1) << "  [" << int(r.seconds * 1000) << " ms, "
            << r.max_rss_kb / 1024 << " MB]\n";
}

const std::string kSceneOut = "s.xml -o out.svg";

INSTANTIATE_TEST_SUITE_P(
    scenes_options_and_styles, HostileInput,
    testing::Values(
        // Style files: devices and FIFOs are never read, big files are refused by their size,
        // and a file's text is not echoed.
        Hostile{"texture_dev_zero", scene_file("<style name=\"a\" texture=\"/dev/zero\"/>"), kSceneOut,
                "/dev/zero", "not a regular file"},
        Hostile{"wiggle_dev_zero", scene_file("<style name=\"a\" wiggle-file=\"/dev/zero\"/>"), kSceneOut,
                "/dev/zero", "not a regular file"},
        Hostile{"texture_fifo",
                [](const std::string& dir) {
                  scene_file("<style name=\"a\" texture=\"fifo\"/>")(dir);
                  mkfifo((dir + "/fifo").c_str(), 0600);
                },
                kSceneOut, "fifo", "not a regular file"},
        Hostile{"texture_sparse_huge",
                [](const std::string& dir) {
                  scene_file("<style name=\"a\" texture=\"big.txt\"/>")(dir);
                  write(dir + "/big.txt", "1\n");
                  fs::resize_file(dir + "/big.txt", inkline::limits::kMaxStyleFileBytes + 1);
                },
                kSceneOut, "big.txt", "more than the limit of 64 MiB"},
        Hostile{"texture_is_passwd", scene_file("<style name=\"a\" texture=\"/etc/passwd\"/>"), kSceneOut,
                "/etc/passwd", "is not a finite number"},
        // Scene files.
        Hostile{"scene_fifo",
                [](const std::string& dir) {
                  write(dir + "/tet.off", kTetrahedron);
                  mkfifo((dir + "/s.xml").c_str(), 0600);
                },
                kSceneOut, "s.xml", "not a regular file"},
        Hostile{"scene_sparse_huge",
                [](const std::string& dir) {
                  write(dir + "/s.xml", "<inkline>");
                  fs::resize_file(dir + "/s.xml", inkline::limits::kMaxSceneFileBytes + 1);
                },
                kSceneOut, "s.xml", "more than the limit of 16 MiB"},
        Hostile{"scene_text_over_lines", scene_file("<camera/>\nline one\nline two\n"), kSceneOut, "s.xml:3",
                "unexpected text 'line one\\nline two'"},
        Hostile{"scene_duplicate_attribute", scene_file("<camera fov=\"20\" fov=\"40\"/>"), kSceneOut, "s.xml:3",
                "attribute 'fov' is given twice"},
        Hostile{"scene_nul_reference", scene_file("<output name=\"a&#0;b\"/>"), kSceneOut, "s.xml:3",
                "character reference to NUL"},
        Hostile{"scene_camera_overflows",
                scene_file("<camera eye=\"1e308,-1e308,1e308\" target=\"-1e308,1e308,-1e308\"/>"), kSceneOut,
                "s.xml:3", "the eye and the target are too far apart"},
        // Options.
        Hostile{"size_overflows_32_bits", tetrahedron(), "tet.off --size 4294967297x4294967297 -o out.svg",
                "'--size'", "each from 1 to 65536"},
        Hostile{"fov_hex", tetrahedron(), "tet.off --fov 0x10 -o out.svg", "'--fov'", "not a finite number"},
        Hostile{"fov_denormal", tetrahedron(), "tet.off --fov 1e-320 -o out.svg", "'--fov'", "at least 0.001"},
        Hostile{"eye_trailing_comma", tetrahedron(), "tet.off --eye 1,2,3, -o out.svg", "'--eye'", "expected 3 numbers"},
        Hostile{"eye_overflows", tetrahedron(), "tet.off --eye 1e200,1e200,1e200 -o out.svg", "'--eye'",
                "too far apart"},
        Hostile{"id_image_over_gl_limit", tetrahedron(),
                "tet.off --size 9000x9000 --id-scale 2 --id-raster gl -o out.svg", "tet.off",
                "more than the OpenGL limit of"},
        Hostile{"id_image_over_cpu_limit", tetrahedron(), "tet.off --size 9000x9000 --id-scale 2 --id-raster cpu -o out.svg",
                "tet.off", "more than the CPU rasterizer's limit of 16384 px"},
        Hostile{"outputs_one_unwritable", tetrahedron(), "tet.off -o out.svg -o tet.off/b.svg", "tet.off/b.svg",
                "tet.off"}),
    [](const testing::TestParamInfo<Hostile>& i) { return std::string(i.param.name); });

}  // namespace

// A full disk: the message says so, and nothing is left (a tmpfs of 16 KiB; needs root to
// mount it, as CI has).
TEST(HostileOutput, a_full_disk_says_no_space_left_and_leaves_nothing) {
  if (!fs::exists(INKLINE_SOURCE_DIR "/samples/meshes/triceratops.off")) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = inkline::test::fresh_dir("hostile-full-disk");
  const std::string small = dir + "/small";
  fs::create_directories(small);
  if (geteuid() != 0 || inkline::test::run_shell("mount -t tmpfs -o size=16k tmpfs '" + small + "' 2>&1").code != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (not root?)";
  const std::string triceratops = INKLINE_SOURCE_DIR "/samples/meshes/triceratops.off";  // 35 kB of SVG
  for (const char* out : {"small/a.svg", "small/a.png", "small/a.pdf"}) {
    const inkline::test::MeasuredRun r =
        inkline::test::run_inkline_measured("render '" + triceratops + "' --hatch -o " + out, dir, 60.0);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(std::string(out) + ": cannot write: No space left on device"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_TRUE(fs::is_empty(small)) << out;
  }
  inkline::test::run_shell("umount '" + small + "'");
}
