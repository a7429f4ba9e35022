// SIGKILL at random moments of a big hatched render (issue "Hardening", docs/reliability.md):
// the files of the run before are intact every time, the set of outputs is never half old
// and half new (or, killed among the renames of the commit, its journal is there for the
// next run to complete), and what a killed run left behind (its temporaries, named for its
// PID) is removed by the next run to the same outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <regex>
#include <utility>
#include <vector>

#include "support/cli.h"
#include "support/scenes.h"

namespace fs = std::filesystem;
using namespace inkline;

namespace {

const std::string kTriceratops = INKLINE_SOURCE_DIR "/samples/meshes/triceratops.off";
const std::vector<std::string> kOutputs = {"k.svg", "k.pdf", "k.png", "k.json"};

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
const char* kSize = "1024x1024";  // the sanitizers slow the 4096² render past reason
#else
const char* kSize = "4096x4096";
#endif

// A file's bytes as compared: the stats without their timings, which change run to run.
std::string comparable(const std::string& name, const std::string& bytes) {
  if (name != "k.json") return bytes;
  static const std::regex ms("\"ms\": \\{[^}]*\\}");
  return std::regex_replace(bytes, ms, "\"ms\": {}");
}

std::vector<std::string> read_set(const std::string& dir) {
  std::vector<std::string> out;
  for (const std::string& f : kOutputs) out.push_back(comparable(f, test::slurp(dir + "/" + f)));
  return out;
}

// The files in dir whose names hold part: ".tmp-" for temporaries, ".commit-" for journals.
std::vector<std::string> named(const std::string& dir, const char* part) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(part) != std::string::npos) out.push_back(e.path().filename().string());
  return out;
}
std::vector<std::string> temporaries(const std::string& dir) { return named(dir, ".tmp-"); }
std::vector<std::string> journals(const std::string& dir) { return named(dir, ".commit-"); }

// Which file of the set is old, new or neither, for the message of a failure.
std::string describe(const std::vector<std::string>& now, const std::vector<std::string>& old_set,
                     const std::vector<std::string>& new_set) {
  std::string out;
  for (size_t i = 0; i < kOutputs.size(); ++i)
    out += kOutputs[i] + (now[i] == old_set[i] ? " old" : now[i] == new_set[i] ? " new" : " neither") + "; ";
  return out;
}

}  // namespace

TEST(kill, outputs_stay_whole_and_the_next_run_clears_the_temporaries) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string render = "render '" + kTriceratops + "' --hatch --size " + kSize +
                             " -q -o k.svg -o k.pdf -o k.png --stats k.json";
  const std::string dir = test::fresh_dir("kill"), reference = test::fresh_dir("kill-reference");

  // The set before (another view) and the set the killed runs would write.
  ASSERT_EQ(test::run_inkline(render + " --eye 3,-1,1", dir).code, 0);
  const std::vector<std::string> old_set = read_set(dir);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(test::run_inkline(render, reference).code, 0);
  const double whole_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<std::string> new_set = read_set(reference);
  ASSERT_NE(old_set, new_set);

  // The moments are random, seeded, within a window that closes in on the writing: a kill
  // that found nothing begun moves its start later, one after the run finished moves its end
  // earlier. On a loaded machine the run's phases shift, and the window follows them.
  std::mt19937 rng(20261215);
  double early = 0.0, late = 1.2 * whole_s;
  int left_temporaries = 0, left_journals = 0, finished = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const double at = std::uniform_real_distribution<double>(early, late)(rng);
    char kill_after[32];
    std::snprintf(kill_after, sizeof kill_after, "%.3f", at);
    // --foreground: timeout kills inkline alone and waits for it; without it, timeout also
    // kills itself, and the next run may start while the killed one is still ending.
    const auto started = std::chrono::steady_clock::now();
    test::run_shell("cd '" + dir + "' && timeout --foreground -s KILL " + kill_after + " '" INKLINE_BINARY "' " + render +
                    " >/dev/null 2>&1");
    const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const std::vector<std::string> now = read_set(dir);
    // Whole, or cut short among the renames of the commit: then its journal is there, and the
    // next run completes it (tests/core/temp_file_test.cpp) before anything else.
    const bool cut_short = !journals(dir).empty();
    EXPECT_TRUE(now == old_set || now == new_set || cut_short)
        << "killed after " << kill_after << " s: a mixed or damaged set: " << describe(now, old_set, new_set);
    if (cut_short) {
      ++left_journals;
      ++left_temporaries;
    } else if (!temporaries(dir).empty()) {
      ++left_temporaries;
    } else if (now == new_set) {  // it finished in time: put the old set back for the next kill
      ++finished;
      late = std::min(at, took_s);  // what a whole run takes now (the load may have changed)
      ASSERT_EQ(test::run_inkline(render + " --eye 3,-1,1", dir).code, 0);
    } else {  // killed before it wrote anything
      early = at;
    }
    if (early >= late) {  // the phases moved (load changed): open the window again around them
      std::swap(early, late);
      early *= 0.8;
      late *= 1.2;
    }
  }
  EXPECT_GT(left_temporaries, 0) << "no kill came while files were written: the test tested nothing";
  std::cout << "    20 kills: " << left_temporaries << " left temporaries (" << left_journals
            << " among the renames), " << finished << " finished first (" << whole_s << " s a run)\n";

  // The next run to the same outputs removes the killed runs' temporaries, and writes the set.
  ASSERT_EQ(test::run_inkline(render, dir).code, 0);
  EXPECT_EQ(temporaries(dir), std::vector<std::string>{});
  EXPECT_EQ(journals(dir), std::vector<std::string>{});
  EXPECT_EQ(read_set(dir), new_set);
}
