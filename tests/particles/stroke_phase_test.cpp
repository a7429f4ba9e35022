// The phase along a stroke (Bourdev §6.5): non-stretching and stretching strokes.
#include "particles/stroke_phase.h"

#include <gtest/gtest.h>

#include <cmath>

#include "particles/phase.h"

using namespace inkline;

TEST(knot_phases, non_stretching_is_one_phase_plus_arc_length) {
  const double P = 16.0;
  const std::vector<double> d = {0.0, 5.0, 12.0, 30.0};
  // Phases that agree with h'_0 = 3, but for noise that averages out.
  const std::vector<std::optional<double>> h = {3.5, std::nullopt, phase::norm(15.0 - 0.5, P), phase::norm(33.0, P)};
  const std::vector<double> out = knot_phases(d, h, P);
  ASSERT_EQ(out.size(), d.size());
  for (size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(out[i] - out[0], d[i], 1e-12);  // arc length
  EXPECT_NEAR(phase::norm(out[0], P), 3.0, 1e-9);  // avg(3.5, 2.5, 3) at the beginning
}

TEST(knot_phases, no_defined_phase_starts_at_zero) {
  const std::vector<double> out = knot_phases({0.0, 4.0}, {std::nullopt, std::nullopt}, 16.0);
  EXPECT_DOUBLE_EQ(out[0], 0.0);
  EXPECT_DOUBLE_EQ(out[1], 4.0);
  StrokePhaseOptions st;
  st.stretching = true;
  EXPECT_DOUBLE_EQ(knot_phases({0.0, 4.0}, {std::nullopt, std::nullopt}, 16.0, st)[1], 4.0);
}

TEST(knot_phases, non_stretching_averages_across_the_period_end) {
  // Phases near 0 from both sides must average near 0, not near P/2.
  const std::vector<double> out = knot_phases({0.0, 0.0}, {15.5, 0.5}, 16.0);
  EXPECT_NEAR(std::abs(phase::diff(phase::norm(out[0], 16.0), 0.0, 16.0)), 0.0, 1e-9);
}

TEST(knot_phases, stretching_with_no_elasticity_keeps_every_defined_phase) {
  const double P = 16.0;
  StrokePhaseOptions st;
  st.stretching = true;
  st.elasticity = 0.0;
  const std::vector<double> d = {0.0, 6.0, 12.0, 18.0};
  const std::vector<std::optional<double>> h = {1.0, 8.0, 14.5, phase::norm(21.0, P)};  // stretched ×7/6
  const std::vector<double> out = knot_phases(d, h, P, st);
  for (size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(phase::norm(out[i], P), *h[i], 1e-9);
  for (size_t i = 1; i < d.size(); ++i) EXPECT_GT(out[i], out[i - 1]);  // unwrapped, increasing
  EXPECT_NEAR(out[3] - out[0], 20.0, 1e-9);  // the stroke's pattern is 20 px long over 18
}

TEST(knot_phases, stretching_interpolates_undefined_phases_with_pdist) {
  const double P = 16.0;
  StrokePhaseOptions st;
  st.stretching = true;
  st.elasticity = 0.0;
  // Between 2 (at 0) and 14 (at 10): pdist = 12, so at 5 the phase is 2 + 6 = 8.
  const std::vector<double> out = knot_phases({0.0, 5.0, 10.0}, {2.0, std::nullopt, 14.0}, P, st);
  EXPECT_NEAR(phase::norm(out[1], P), 8.0, 1e-9);
  // With one side only: carried by arc length from the nearest defined one.
  const std::vector<double> one = knot_phases({0.0, 5.0, 10.0}, {std::nullopt, std::nullopt, 14.0}, P, st);
  EXPECT_NEAR(phase::norm(one[1], P), 9.0, 1e-9);
  EXPECT_NEAR(phase::norm(one[0], P), 4.0, 1e-9);
}

TEST(knot_phases, elasticity_pulls_towards_arc_length_coherence) {
  const double P = 16.0;
  const std::vector<double> d = {0.0, 4.0, 8.0, 12.0, 16.0};
  // One knot 2 px off its neighbours' arc-length pattern.
  const std::vector<std::optional<double>> h = {0.0, 4.0, 10.0, 12.0, 0.0};
  double last_off = 1e9;
  for (double e : {0.0, 0.3, 0.6, 0.9}) {
    StrokePhaseOptions st;
    st.stretching = true;
    st.elasticity = e;
    const std::vector<double> out = knot_phases(d, h, P, st);
    const double off = std::abs(phase::diff(8.0, phase::norm(out[2], P), P));
    EXPECT_LT(off, last_off + 1e-12);  // more elastic: nearer the arc-length phase 8
    last_off = off;
  }
  EXPECT_LT(last_off, 1.0);
}

TEST(knot_phases, a_stretching_period_stays_within_half_and_twice) {
  StrokePhaseOptions st;
  st.stretching = true;
  st.elasticity = 0.0;
  // Phases that would ask a piece of 4 px to advance by 12 (or by −4).
  const std::vector<double> out = knot_phases({0.0, 4.0, 8.0}, {0.0, 12.0, 8.0}, 16.0, st);
  for (size_t i = 1; i < out.size(); ++i) {
    EXPECT_GE(out[i] - out[i - 1], 2.0 - 1e-12);
    EXPECT_LE(out[i] - out[i - 1], 8.0 + 1e-12);
  }
}
