// Files appear whole or not at all: temporaries are new files under unpredictable names that
// say whose they are, a set of files is committed together, nothing is left on failure or on
// SIGTERM, a dead run's temporaries are removed and a live run's kept, and an output path
// that is not a regular file is never replaced.
#include "core/temp_file.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/errors.h"
#include "support/scenes.h"

namespace fs = std::filesystem;
using namespace inkline;

namespace {

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(temp_file, names_are_new_unpredictable_and_say_whose) {
  const std::string dir = test::fresh_dir("temp-names");
  TempFile a(dir + "/out.svg"), b(dir + "/out.svg");
  const std::regex name("out\\.svg\\.tmp-" + std::to_string(::getpid()) + "-[0-9a-f]{16}");
  EXPECT_TRUE(std::regex_match(fs::path(a.path()).filename().string(), name)) << a.path();
  EXPECT_NE(a.path(), b.path());
  EXPECT_TRUE(fs::is_regular_file(a.path()));
  EXPECT_EQ(fs::file_size(a.path()), 0u);
  // A link planted where an old, predictable name would have been is never written through.
  std::ofstream(dir + "/victim") << "keep me";
  fs::create_symlink(dir + "/victim", dir + "/out.svg.tmp-" + std::to_string(::getpid()));
  std::ofstream(a.path()) << "new";
  a.commit();
  EXPECT_EQ(test::slurp(dir + "/out.svg"), "new");
  EXPECT_EQ(test::slurp(dir + "/victim"), "keep me");
}

TEST(temp_file, a_non_regular_target_is_never_replaced) {
  const std::string dir = test::fresh_dir("temp-special");
  ASSERT_EQ(::mkfifo((dir + "/pipe.svg").c_str(), 0600), 0);
  fs::create_directory(dir + "/folder.svg");
  EXPECT_THROW(TempFile(dir + "/pipe.svg"), InputError);
  EXPECT_THROW(TempFile(dir + "/folder.svg"), InputError);
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"folder.svg", "pipe.svg"}));
}

TEST(temp_file, output_files_commit_together_or_leave_nothing) {
  const std::string dir = test::fresh_dir("temp-batch");
  std::ofstream(dir + "/blocker") << "a file, not a folder";
  std::ofstream(dir + "/old.svg") << "what the user had";
  {
    OutputFiles files;
    files.add(dir + "/old.svg", "new");
    files.add(dir + "/new/deeper/a.png", "png");
    EXPECT_THROW(files.add(dir + "/blocker/b.pdf", "pdf"), InputError);
  }  // not committed: nothing renamed, temporaries and the folders it made removed
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"blocker", "old.svg"}));
  EXPECT_EQ(test::slurp(dir + "/old.svg"), "what the user had");
  OutputFiles files;
  files.add(dir + "/old.svg", "new");
  files.add(dir + "/new/a.png", "png");
  EXPECT_EQ(files.commit(), (std::vector<std::string>{dir + "/old.svg", dir + "/new/a.png"}));
  EXPECT_EQ(test::slurp(dir + "/old.svg"), "new");
  EXPECT_EQ(names_in(dir + "/new"), (std::vector<std::string>{"a.png"}));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"blocker", "new", "old.svg"})) << "no journal is left";
}

TEST(temp_file, stale_temporaries_of_dead_runs_go_live_ones_stay) {
  const std::string dir = test::fresh_dir("temp-stale");
  const pid_t dead = [] {  // a process that has exited: its PID is free
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    return child;
  }();
  const std::string target = dir + "/f.svg";
  for (const std::string& n : std::vector<std::string>{"f.svg.tmp-" + std::to_string(dead) + "-0123456789abcdef",
                               "f.svg.tmp-" + std::to_string(dead),        // the older form
                               "f.svg.tmp-1-0123456789abcdef",             // init: alive
                               "f.svg.tmp-" + std::to_string(::getpid()) + "-0123456789abcdef",  // ours
                               "f.svg.tmp-notes", "g.svg.tmp-" + std::to_string(dead)})
    std::ofstream(dir + "/" + n) << "x";
  remove_stale_temporaries({target});
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"f.svg.tmp-1-0123456789abcdef",
                                                      "f.svg.tmp-" + std::to_string(::getpid()) + "-0123456789abcdef",
                                                      "f.svg.tmp-notes", "g.svg.tmp-" + std::to_string(dead)}));
}

namespace {

pid_t ended_process() {  // a process that has exited and been collected: its PID is free
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

}  // namespace

// A run killed among the renames of its commit: its journal names the renames, and the next
// run completes them, so the set is whole again (all new). A journal without its last line
// was written by a run killed before its first rename: only removed.
TEST(temp_file, a_commit_cut_short_is_completed_by_the_next_run) {
  const std::string dir = fs::absolute(test::fresh_dir("temp-journal")).string();
  const std::string pid = std::to_string(ended_process());
  auto temp = [&](const std::string& target) { return dir + "/" + target + ".tmp-" + pid + "-0123456789abcdef"; };
  for (const char* t : {"a.svg", "b.pdf", "c.json"}) std::ofstream(dir + "/" + t) << "old";
  // a.svg was renamed, then the run was killed: b.pdf and c.json are still temporaries.
  std::ofstream(dir + "/a.svg") << "new";
  std::ofstream(temp("b.pdf")) << "new";
  std::ofstream(temp("c.json")) << "new";
  std::ofstream(dir + "/a.svg.commit-" + pid + "-0123456789abcdef")
      << "inkline commit journal 1\n" << temp("a.svg") << "\t" << dir << "/a.svg\n"
      << temp("b.pdf") << "\t" << dir << "/b.pdf\n" << temp("c.json") << "\t" << dir << "/c.json\nend\n";
  remove_stale_temporaries({dir + "/a.svg", dir + "/b.pdf", dir + "/c.json"});
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.svg", "b.pdf", "c.json"}));
  for (const char* t : {"a.svg", "b.pdf", "c.json"}) EXPECT_EQ(test::slurp(dir + "/" + t), "new") << t;

  // Killed while writing the journal: nothing was renamed, the temporaries go.
  std::ofstream(temp("b.pdf")) << "newer";
  std::ofstream(dir + "/a.svg.commit-" + pid + "-00000000000000ff")
      << "inkline commit journal 1\n" << temp("b.pdf") << "\t" << dir << "/b.pdf\n";
  remove_stale_temporaries({dir + "/a.svg", dir + "/b.pdf"});
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a.svg", "b.pdf", "c.json"}));
  EXPECT_EQ(test::slurp(dir + "/b.pdf"), "new");
}

// A journal renames only its own run's temporary of the target beside it: a forged one
// cannot move another file onto a target, nor a temporary into another folder.
TEST(temp_file, a_journal_renames_only_its_own_temporaries) {
  const std::string dir = fs::absolute(test::fresh_dir("temp-forged")).string();
  fs::create_directory(dir + "/elsewhere");
  const std::string pid = std::to_string(ended_process()), other = std::to_string(ended_process());
  std::ofstream(dir + "/a.svg") << "old";
  std::ofstream(dir + "/secret") << "secret";
  std::ofstream(dir + "/a.svg.tmp-" + other + "-0123456789abcdef") << "another run's";
  std::ofstream(dir + "/b.svg.tmp-" + pid + "-0123456789abcdef") << "b's";
  std::ofstream(dir + "/a.svg.commit-" + pid + "-0123456789abcdef")
      << "inkline commit journal 1\n"
      << dir << "/secret\t" << dir << "/a.svg\n"                                     // not a temporary
      << dir << "/a.svg.tmp-" << other << "-0123456789abcdef\t" << dir << "/a.svg\n"  // another PID's
      << dir << "/b.svg.tmp-" << pid << "-0123456789abcdef\t" << dir << "/a.svg\n"    // another target's
      << dir << "/b.svg.tmp-" << pid << "-0123456789abcdef\t" << dir << "/elsewhere/b.svg\n"  // another folder
      << "end\n";
  remove_stale_temporaries({dir + "/a.svg"});
  EXPECT_EQ(test::slurp(dir + "/a.svg"), "old");
  EXPECT_EQ(test::slurp(dir + "/secret"), "secret");
  EXPECT_TRUE(fs::is_empty(dir + "/elsewhere"));
  EXPECT_FALSE(fs::exists(dir + "/a.svg.commit-" + pid + "-0123456789abcdef")) << "the journal is removed";
}

// A killed run whose parent has not collected it yet (a zombie, as `timeout -s KILL` leaves
// its child) will never write again: its temporaries go; a live child's stay.
TEST(temp_file, a_zombie_runs_temporaries_go) {
  const std::string dir = test::fresh_dir("temp-zombie");
  const pid_t zombie = ::fork();
  if (zombie == 0) ::_exit(0);
  const pid_t alive = ::fork();
  if (alive == 0) {
    ::pause();
    ::_exit(0);
  }
  // Wait until the first child has exited; WNOWAIT leaves it a zombie (nobody collects it).
  siginfo_t info{};
  for (int i = 0; i < 5000; ++i) {
    info.si_pid = 0;
    if (::waitid(P_PID, zombie, &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == zombie) break;
    ::usleep(1000);
  }
  ASSERT_EQ(info.si_pid, zombie);
  const std::string z = "f.svg.tmp-" + std::to_string(zombie) + "-0123456789abcdef";
  const std::string a = "f.svg.tmp-" + std::to_string(alive) + "-0123456789abcdef";
  std::ofstream(dir + "/" + z) << "x";
  std::ofstream(dir + "/" + a) << "x";
  remove_stale_temporaries({dir + "/f.svg"});
  EXPECT_EQ(names_in(dir), std::vector<std::string>{a});
  ::kill(alive, SIGKILL);
  ::waitpid(alive, nullptr, 0);
  ::waitpid(zombie, nullptr, 0);
}

TEST(temp_file, sigterm_removes_the_temporaries) {
  const std::string dir = test::fresh_dir("temp-signal");
  const pid_t child = ::fork();
  if (child == 0) {
    TempFile t(dir + "/out.svg");
    std::ofstream(t.path()) << "half";
    std::ofstream(dir + "/ready") << t.path();
    ::raise(SIGTERM);
    ::_exit(3);  // not reached
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  ASSERT_TRUE(fs::exists(dir + "/ready"));
  EXPECT_FALSE(fs::exists(test::slurp(dir + "/ready")));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"ready"}));
}
