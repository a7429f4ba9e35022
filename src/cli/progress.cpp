#include "cli/progress.h"

#include <cstdio>
#include <unistd.h>

namespace inkline {
namespace {

/// The line is redrawn at most this often (and at the last frame) [ms].
constexpr double kRedrawMs = 100.0;

}  // namespace

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(int total, bool shown) : total_(total), shown_(shown) {}

Progress::~Progress() {
  if (shown_ && last_drawn_ms_ >= 0.0) std::fputc('\n', stderr);
}

std::string Progress::line(int done, int total, double seconds) {
  char buf[128];
  const double fps = seconds > 0.0 ? done / seconds : 0.0;
  const double left = fps > 0.0 ? (total - done) / fps : 0.0;
  std::snprintf(buf, sizeof buf, "  %d/%d frames  %.1f fps  %.1f s left", done, total, fps, left);
  return buf;
}

void Progress::frame_done() {
  ++done_;
  if (!shown_) return;
  const double now = timer_.ms();
  if (done_ < total_ && last_drawn_ms_ >= 0.0 && now - last_drawn_ms_ < kRedrawMs) return;
  last_drawn_ms_ = now;
  std::fprintf(stderr, "\r%s\033[K", line(done_, total_, now / 1000.0).c_str());
  std::fflush(stderr);
}

}  // namespace inkline
