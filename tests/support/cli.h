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

/// How much slower the sanitizer build (the debug preset) runs than the release build, for
/// the generous time bounds of the hostile-input tests; 1 in an optimised build.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
inline constexpr double kSanitizerSlowdown = 4.0;
inline constexpr bool kSanitized = true;
#else
inline constexpr double kSanitizerSlowdown = 1.0;
inline constexpr bool kSanitized = false;
#endif

/// A run with what it cost, for the bounds the hostile-input tests assert.
struct MeasuredRun : CommandRun {
  double seconds = 0.0;      // wall-clock time
  long max_rss_kb = 0;       // peak resident memory [KiB]
  bool killed_late = false;  // still running after kill_after_s, and killed
};

/// Runs `inkline ARGS` (split by the shell) in cwd, as run_inkline does, and measures it;
/// a run past kill_after_s seconds is killed (a hang must not hang the suite). A non-zero
/// address_space_kib limits the program's address space (RLIMIT_AS), so that a huge
/// allocation fails at once; AddressSanitizer reserves terabytes of it, so sanitized builds
/// must pass 0 and check max_rss_kb instead.
MeasuredRun run_inkline_measured(const std::string& args, const std::string& cwd, double kill_after_s,
                                 long address_space_kib = 0);

}  // namespace inkline::test
