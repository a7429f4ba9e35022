#include "support/cli.h"

#include <array>
#include <cstdio>
#include <sys/wait.h>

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

}  // namespace inkline::test
