// The progress line of a sequence: frames done of the total, frames per second, time left.
#include "cli/progress.h"

#include <gtest/gtest.h>

using namespace inkline;

TEST(progress, line_gives_frames_rate_and_time_left) {
  EXPECT_EQ(Progress::line(37, 120, 0.148), "  37/120 frames  250.0 fps  0.3 s left");
  EXPECT_EQ(Progress::line(120, 120, 0.5), "  120/120 frames  240.0 fps  0.0 s left");
  EXPECT_EQ(Progress::line(0, 10, 0.0), "  0/10 frames  0.0 fps  0.0 s left");
}
