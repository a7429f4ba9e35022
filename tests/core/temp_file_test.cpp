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
