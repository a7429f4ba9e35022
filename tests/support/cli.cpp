#include "support/cli.h"

#include <array>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace inkline::test {

CommandRun run_shell(const std::string& command) {
  CommandRun r;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

CommandRun run_inkline(const std::string& args, const std::string& cwd) {
  return run_shell("cd '" + cwd + "' && '" INKLINE_BINARY "' " + args + " 2>&1");
}

MeasuredRun run_inkline_measured(const std::string& args, const std::string& cwd, double kill_after_s,
                                 long address_space_kib) {
  MeasuredRun r;
  int out[2];
  if (pipe2(out, O_CLOEXEC) != 0) return r;
  const std::string command = "exec '" INKLINE_BINARY "' " + args;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return r;
  if (pid == 0) {  // the child: the shell splits the arguments, then becomes inkline
    dup2(out[1], 1);
    dup2(out[1], 2);
    if (chdir(cwd.c_str()) != 0) _exit(127);
    if (address_space_kib > 0) {
      const rlim_t bytes = rlim_t(address_space_kib) * 1024;
      const rlimit limit{bytes, bytes};
      if (setrlimit(RLIMIT_AS, &limit) != 0) _exit(127);
    }
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::array<char, 4096> buf;
  for (;;) {
    const double left = kill_after_s - elapsed();
    if (left <= 0.0) {
      kill(pid, SIGKILL);
      r.killed_late = true;
      break;
    }
    pollfd p{out[0], POLLIN, 0};
    if (poll(&p, 1, int(left * 1000.0) + 1) <= 0) continue;
    const ssize_t n = read(out[0], buf.data(), buf.size());
    if (n <= 0) break;  // the end: inkline closed its output (exited)
    r.output.append(buf.data(), size_t(n));
  }
  close(out[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.seconds = elapsed();
  r.max_rss_kb = usage.ru_maxrss;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace inkline::test
