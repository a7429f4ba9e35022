// inkline plan and --warmup (issue "Long animations on many machines"): an animation split into
// chunks of frames, each run as its own process, against the same animation in one run.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "cli/plan_command.h"
#include "support/cli.h"
#include "support/dash_crawl.h"
#include "support/scenes.h"

namespace fs = std::filesystem;
using namespace inkline;
using test::run_inkline;
using test::run_shell;
using test::slurp;

namespace {

const std::string kTriceratops = INKLINE_SOURCE_DIR "/samples/meshes/triceratops.off";
// The coherence issues' view: 2° a frame.
const std::string kView = " --fit --eye 2.5,-2.5,1.8 --up 0,0,1 --fov 35 ";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

std::string frame_file(const std::string& dir, int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/f-%04d.svg", k);
  return dir + buf;
}

// Runs `inkline plan ARGS` in dir, then each command it printed (on stdout; its warnings go to
// stderr), one after the other.
void run_plan(const std::string& args, const std::string& dir, size_t chunks) {
  const test::CommandRun plan = run_shell("cd '" + dir + "' && '" INKLINE_BINARY "' plan " + args + " 2>/dev/null");
  ASSERT_EQ(plan.code, 0) << plan.output;
  const std::vector<std::string> commands = lines_of(plan.output);
  ASSERT_EQ(commands.size(), chunks) << plan.output;
  for (const std::string& c : commands) {
    const test::CommandRun r = run_shell("cd '" + dir + "' && " + c + " 2>&1");
    ASSERT_EQ(r.code, 0) << c << "\n" << r.output;
  }
}

// The frames first..last of two folders, byte for byte.
int frames_equal(const std::string& a, const std::string& b, int first, int last) {
  int same = 0;
  for (int k = first; k <= last; ++k) {
    EXPECT_TRUE(fs::exists(frame_file(b, k))) << frame_file(b, k);
    same += fs::exists(frame_file(b, k)) && slurp(frame_file(a, k)) == slurp(frame_file(b, k));
  }
  return same;
}

double seam(const std::string& dir, int k) {  // the jumped share of the pair (k, k + 1)
  return test::jumped_share(test::dash_centres(frame_file(dir, k)), test::dash_centres(frame_file(dir, k + 1)), 2.0);
}

}  // namespace

TEST(plan, splits_the_frames_into_even_chunks_with_their_warmup) {
  const std::vector<Chunk> c = split_frames(1, 48, 4, 24, 1);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].first, 1); EXPECT_EQ(c[0].last, 12); EXPECT_EQ(c[0].warmup, 0);
  EXPECT_EQ(c[1].first, 13); EXPECT_EQ(c[1].last, 24); EXPECT_EQ(c[1].warmup, 12);  // the timeline starts at 1
  EXPECT_EQ(c[3].first, 37); EXPECT_EQ(c[3].last, 48); EXPECT_EQ(c[3].warmup, 24);
  // Uneven: every frame once, in order, lengths within one of each other.
  const std::vector<Chunk> u = split_frames(5, 14, 4, 3, 1);
  int next = 5;
  for (const Chunk& k : u) {
    EXPECT_EQ(k.first, next);
    EXPECT_GE(k.last - k.first + 1, 2);
    EXPECT_LE(k.last - k.first + 1, 3);
    next = k.last + 1;
  }
  EXPECT_EQ(next, 15);
  EXPECT_EQ(u[0].warmup, 3);  // frames 2-4 lie in the timeline
  const std::vector<Chunk> one = split_frames(7, 7, 1, 0, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].first, 7); EXPECT_EQ(one[0].last, 7);
}

TEST(plan, shell_quoting_reads_back_unchanged) {
  for (const std::string w : {"plain-word_1.svg", "two words", "it's", "$HOME", "a\"b", "back\\slash", "",
                              "f-####.svg", "*", "semi;colon", "new\nline", "é"}) {
    const test::CommandRun r = run_shell("printf '%s' " + shell_quote(w));
    EXPECT_EQ(r.code, 0) << w;
    EXPECT_EQ(r.output, w) << shell_quote(w);
  }
  EXPECT_EQ(shell_quote("out/f-####.svg"), "'out/f-####.svg'");  // # starts a comment
  EXPECT_EQ(shell_quote("--frames"), "--frames");
}

TEST(plan, chunks_with_the_whole_prefix_warmed_up_equal_one_run_byte_for_byte) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("plan-whole-prefix");
  // Dashes carry their phases and hatch strokes carry themselves: with every frame before a
  // chunk warmed up, each chunk hands itself what the uninterrupted run did.
  for (const std::string style : {"--style dashed", "--hatch"}) {
    const std::string opts = "'" + kTriceratops + "'" + kView + "--size 160x120 --frames 1-12 --turntable 24 " + style;
    fs::remove_all(dir + "/u"), fs::remove_all(dir + "/c");
    ASSERT_EQ(run_inkline("render " + opts + " -q -o 'u/f-####.svg'", dir).code, 0);
    run_plan(opts + " --chunks 3 --warmup 12 -q -o 'c/f-####.svg'", dir, 3);
    EXPECT_EQ(frames_equal(dir + "/u", dir + "/c", 1, 12), 12) << style;
  }
}

TEST(plan, chunks_of_lines_that_carry_nothing_need_no_warmup) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("plan-plain");
  const std::string opts = "'" + kTriceratops + "'" + kView + "--size 160x120 --frames 1-12 --turntable 90";
  ASSERT_EQ(run_inkline("render " + opts + " -q -o 'u/f-####.svg'", dir).code, 0);
  run_plan(opts + " --chunks 4 --warmup 0 -q -o 'c/f-####.svg' --stats s.json", dir, 4);
  EXPECT_EQ(frames_equal(dir + "/u", dir + "/c", 1, 12), 12);
  // --stats: one file per chunk; a plain style warms nothing up (nothing is carried).
  for (int i = 0; i < 4; ++i) {
    const std::string json = slurp(dir + "/s.chunk" + std::to_string(i) + ".json");
    EXPECT_NE(json.find("\"warmup_frames\": 0"), std::string::npos) << json;
  }
}

TEST(plan, a_warmed_up_seam_is_an_ordinary_frame_pair_when_the_phases_settle) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("plan-seam");
  // docs/distributed.md, "Seams": 2° a frame, a seam between frames 24 and 25.
  const std::string opts = "'" + kTriceratops + "'" + kView +
                           "--size 512x512 --frames 1-48 --turntable 96 --style dashed --phase-settle 0.3";
  ASSERT_EQ(run_inkline("render " + opts + " -q -o 'u/f-####.svg'", dir).code, 0);
  double most = 0.0;  // the uninterrupted run's worst frame pair
  for (int k = 1; k < 48; ++k) most = std::max(most, seam(dir + "/u", k));
  run_plan(opts + " --chunks 2 --warmup 0 -q -o 'k0/f-####.svg'", dir, 2);
  run_plan(opts + " --chunks 2 --warmup 12 -q -o 'k12/f-####.svg'", dir, 2);
  EXPECT_GT(seam(dir + "/k0", 24), most + 0.1) << "without warm-up the chunk starts its phases anew";
  EXPECT_LE(seam(dir + "/k12", 24), most);
}

TEST(plan, warmup_frames_are_counted_in_the_stats_and_lie_within_the_timeline) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("plan-warmup-stats");
  const std::string opts = "render '" + kTriceratops + "' --size 96x96 --timeline 1-20 --turntable 40 --style dashed -q ";
  ASSERT_EQ(run_inkline(opts + "--frames 6-8 --warmup 3 -o 'a/f-####.svg' --stats a.json", dir).code, 0);
  EXPECT_NE(slurp(dir + "/a.json").find("\"warmup_frames\": 3"), std::string::npos);
  ASSERT_EQ(run_inkline(opts + "--frames 3-4 --warmup 10 -o 'b/f-####.svg' --stats b.json", dir).code, 0);
  EXPECT_NE(slurp(dir + "/b.json").find("\"warmup_frames\": 2"), std::string::npos);  // frames 1-2
  EXPECT_FALSE(fs::exists(dir + "/a/f-0005.svg"));
  EXPECT_TRUE(fs::exists(dir + "/a/f-0006.svg"));
}

TEST(plan, writes_a_slurm_array_job) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("plan-slurm");
  const test::CommandRun r = run_inkline(
      "plan '" + kTriceratops + "' --frames 1-30 --turntable 60 --chunks 3 -o 'out/f-####.svg' --slurm job.sh", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, "job.sh\n");
  const std::string job = slurp(dir + "/job.sh");
  EXPECT_NE(job.find("#SBATCH --array=0-2\n"), std::string::npos) << job;
  EXPECT_NE(job.find("#SBATCH --chdir=" + fs::canonical(dir).string() + "\n"), std::string::npos) << job;
  EXPECT_NE(job.find("#SBATCH --output=inkline-%A_%a.log\n"), std::string::npos) << job;
  for (const char* chunk : {"  0) exec ", "--frames 1-10 --warmup 0 --resume", "  2) exec ",
                            "--frames 21-30 --warmup 20 --resume", "--timeline 1-30", "--threads 1"})
    EXPECT_NE(job.find(chunk), std::string::npos) << chunk << "\n" << job;
  EXPECT_EQ(run_shell("bash -n '" + dir + "/job.sh'").code, 0);  // it parses
  // Run outside Slurm, it says what it is for.
  const test::CommandRun bare = run_shell("cd '" + dir + "' && bash job.sh 2>&1");
  EXPECT_NE(bare.code, 0);
  EXPECT_NE(bare.output.find("run this script with sbatch"), std::string::npos) << bare.output;
}

TEST(plan, refuses_what_cannot_be_split) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("plan-refuses");
  const std::string mesh = "'" + kTriceratops + "' ";
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {mesh + "--chunks 2 -o 'f-####.svg'", "this is a still"},
           {mesh + "--frames 1-8 --turntable 90 --chunks 2 -o all.pdf", "holds the whole sequence"},
           {mesh + "--frames 1-8 --turntable 90 --chunks 9 -o 'f-####.svg'", "at most one chunk per frame"},
           {mesh + "--frames 1-8 --turntable 90 -o 'f-####.svg'", "give --chunks N"},
           {mesh + "--frames 1-8 --chunks 0 -o 'f-####.svg'", "option '--chunks'"},
           {mesh + "--frames 1-8 --chunks 2 --warmup -1 -o 'f-####.svg'", "option '--warmup'"},
           {mesh + "--frames 1-8 --chunks 2 --bogus", "unknown option '--bogus'"},
       }) {
    const test::CommandRun r = run_inkline("plan " + c.args, dir);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  }
  EXPECT_TRUE(fs::is_empty(dir));  // nothing written
}

TEST(plan, warns_of_the_seams_a_warmup_cannot_hide) {
  if (!fs::exists(kTriceratops)) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("plan-warns");
  const std::string args = "plan '" + kTriceratops + "' --frames 1-20 --turntable 40 --chunks 2 -o 'f-####.svg' ";
  const test::CommandRun plain = run_inkline(args, dir);
  EXPECT_EQ(plain.output.find("warning"), std::string::npos) << plain.output;
  const test::CommandRun dashed = run_inkline(args + "--style dashed", dir);
  EXPECT_NE(dashed.output.find("warning: dash phases carried with --phase-settle 0"), std::string::npos) << dashed.output;
  const test::CommandRun settled = run_inkline(args + "--style dashed --phase-settle 0.3", dir);
  EXPECT_EQ(settled.output.find("warning"), std::string::npos) << settled.output;
  const test::CommandRun hatched = run_inkline(args + "--hatch", dir);
  EXPECT_NE(hatched.output.find("warning: hatch strokes carried"), std::string::npos) << hatched.output;
  EXPECT_EQ(run_inkline(args + "--hatch --coherence off", dir).output.find("warning"), std::string::npos);
}
