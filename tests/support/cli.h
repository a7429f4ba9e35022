#pragma once
// Running programs as a user does, in tests: a shell command's exit code and output, and
// the inkline program in a folder.
#include <string>

namespace inkline::test {

struct CommandRun {
  int code = -1;       // the exit code; -1 when killed by a signal
  std::string output;  // what it wrote to stdout (and stderr, for run_inkline)
};

/// Runs a shell command; output is its standard output.
CommandRun run_shell(const std::string& command);

/// Runs `inkline ARGS` in the folder cwd; output is stdout and stderr together.
CommandRun run_inkline(const std::string& args, const std::string& cwd);

}  // namespace inkline::test
