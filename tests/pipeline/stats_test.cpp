#include "pipeline/stats.h"

#include <gtest/gtest.h>

using namespace inkline;

TEST(stats, dotted_keys_nest_in_place) {
  FrameStats s;
  s.frame = 3;
  s.add_ms("detect", 0.25);
  s.add_count("faces", 12);
  s.add_count("faces_dropped.degenerate", 1);
  s.add_count("segments", 7);
  s.add_count("faces_dropped.non_manifold", 0);
  EXPECT_EQ(stats_json({s}),
            "{\"frames\": [\n  {\"frame\": 3, \"ms\": {\"detect\": 0.2500}, \"counts\": "
            "{\"faces\": 12, \"faces_dropped\": {\"degenerate\": 1, \"non_manifold\": 0}, "
            "\"segments\": 7}}\n]}\n");
  EXPECT_EQ(s.get_count("segments"), 7);
  EXPECT_EQ(s.get_ms("absent", -1), -1);
}

TEST(stats, non_finite_values_are_null) {
  FrameStats s;
  s.add_ms("x", 1.0 / 0.0);
  EXPECT_NE(stats_json({s}).find("\"x\": null"), std::string::npos);
}
