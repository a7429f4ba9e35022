#include "pipeline/run_frames.h"

#include <exception>
#include <future>
#include <optional>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/timer.h"

namespace inkline {
namespace {

// part() for frame k; its InputError names the frame (when the camera's did not already).
template <class Part>
auto naming_frame(int k, Part&& part) {
  try {
    return part();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.find("frame " + std::to_string(k) + ":") != std::string::npos) throw;
    throw InputError("frame " + std::to_string(k) + ": " + what);
  }
}

}  // namespace

bool run_frames(Sequence& sequence, SceneRenderers& renderers, const std::vector<int>& frames, bool draw_ahead,
                const FrameDone& done) {
  if (!draw_ahead || frames.size() < 2) {
    for (size_t i = 0; i < frames.size(); ++i) {
      Timer t;
      const FrameResult r = naming_frame(frames[i], [&] { return sequence.render(frames[i], renderers); });
      done(i, r, t.ms());
    }
    return false;
  }
  auto draw = [&](size_t i) { return naming_frame(frames[i], [&] { return sequence.draw(frames[i], renderers); }); };
  DrawnFrame next = draw(0);
  std::optional<FrameResult> last;  // finished, not yet handed to done
  double last_ms = 0.0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const double drawn_ms = next.draw_ms;
    // (An exception leaving this loop waits for the helper: the future's destructor.)
    std::future<std::pair<FrameResult, double>> finishing =
        std::async(std::launch::async, [&sequence, k = frames[i], drawn = std::move(next)]() mutable {
          Timer t;
          FrameResult r = naming_frame(k, [&] { return sequence.finish(std::move(drawn)); });
          return std::pair{std::move(r), t.ms()};
        });
    if (last) done(i - 1, *last, last_ms);
    std::exception_ptr drawing_failed;  // raised once this frame is done, as one thread would
    if (i + 1 < frames.size()) try {
        next = draw(i + 1);
      } catch (...) {
        drawing_failed = std::current_exception();
      }
    auto [r, finish_ms] = finishing.get();
    last = std::move(r);
    last_ms = drawn_ms + finish_ms;
    if (drawing_failed) {
      done(i, *last, last_ms);
      std::rethrow_exception(drawing_failed);
    }
  }
  done(frames.size() - 1, *last, last_ms);
  return true;
}

}  // namespace inkline
