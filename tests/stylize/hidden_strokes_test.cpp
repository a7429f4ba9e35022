// Hidden lines drawn: dashes fitted to begin and end on a dash at path ends and corners.
#include "stylize/hidden_strokes.h"

#include <gtest/gtest.h>

#include <numeric>

#include "core/tolerances.h"

namespace inkline {
namespace {

double drawn(const std::vector<double>& dash) {  // the lengths but the closing gap
  return std::accumulate(dash.begin(), dash.end() - 1, 0.0);
}

TEST(fitted_dashes, a_straight_line_begins_and_ends_on_a_dash) {
  const std::vector<double> d = fitted_dashes({{0, 0}, {100, 0}}, false, 9.0, 2.25);
  ASSERT_GE(d.size(), 4u);
  EXPECT_EQ(d.size() % 2, 0u);  // on/off pairs: the array never restarts off its phase
  EXPECT_NEAR(drawn(d), 100.0, 1e-9);
  EXPECT_GE(d.back(), 100.0);   // the closing gap is never reached
  EXPECT_EQ(d[0], d[d.size() - 2]);  // the first and last dash alike
  const double k = d[0] / 9.0;  // dashes and gaps stretched alike, within the bound
  EXPECT_NEAR(d[1] / 2.25, k, 1e-12);
  EXPECT_LE(std::max(k, 1 / k), tol::kHiddenDashMaxStretch);
}

// At a corner the dash of each side joins into one that turns it; a gentle bend is no corner.
TEST(fitted_dashes, corners) {
  const std::vector<double> L = fitted_dashes({{0, 0}, {50, 0}, {50, 50}}, false, 9.0, 2.25);
  const std::vector<double> one = fitted_dashes({{0, 0}, {50, 0}}, false, 9.0, 2.25);
  EXPECT_NEAR(drawn(L), 100.0, 1e-9);
  // The side's pattern, then its last dash and the next side's first as one.
  EXPECT_EQ(L.size(), 2 * (one.size() - 1));
  EXPECT_NEAR(L[one.size() - 2], 2 * one[0], 1e-12);
  const std::vector<double> bend = fitted_dashes({{0, 0}, {50, 0}, {100, 10}}, false, 9.0, 2.25);
  EXPECT_NEAR(bend[0], bend[bend.size() - 2], 1e-12);  // one piece: no double dash inside
  for (size_t i = 0; i + 1 < bend.size(); i += 2) EXPECT_NEAR(bend[i], bend[0], 1e-12);
}

// Too short for one gap: solid (no dash array); a solid piece between dashed ones is one dash.
TEST(fitted_dashes, short_pieces_are_solid) {
  EXPECT_TRUE(fitted_dashes({{0, 0}, {12, 0}}, false, 9.0, 2.25).empty());
  EXPECT_TRUE(fitted_dashes({{0, 0}}, false, 9.0, 2.25).empty());
  EXPECT_TRUE(fitted_dashes({{0, 0}, {0, 0}}, false, 9.0, 2.25).empty());
  EXPECT_TRUE(fitted_dashes({{0, 0}, {4000, 0}}, false, 0.3, 0.1).empty());  // a hairline: solid
  const std::vector<double> d = fitted_dashes({{0, 0}, {40, 0}, {40, 5}, {80, 5}}, false, 9.0, 2.25);
  EXPECT_NEAR(drawn(d), 85.0, 1e-9);
}

// A closed loop: its first point is a corner, so the pattern fills it whole.
TEST(fitted_dashes, closed) {
  const std::vector<double> d = fitted_dashes({{0, 0}, {40, 0}, {40, 40}, {0, 40}}, true, 9.0, 2.25);
  EXPECT_NEAR(drawn(d), 160.0, 1e-9);
}

// Strokes: the hidden style of the mesh, thinner than the visible line; mm widths as px.
TEST(hidden_strokes, styles) {
  Path p;
  p.points = {{0, 0}, {100, 0}};
  p.depth = {0, 0};
  p.kind = EdgeKind::Silhouette;
  p.mesh = 1;
  StyleOptions plain;
  std::vector<Stroke> s = hidden_strokes({p}, plain);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].width, 0.75);  // half the plain 1.5 px line
  EXPECT_EQ(s[0].paint, Paint::Stroke);
  EXPECT_EQ(s[0].kind, EdgeKind::Silhouette);
  EXPECT_FALSE(s[0].dash.empty());
  EXPECT_NEAR(s[0].dash[0], 12 * 0.75, 12 * 0.75 * 0.5);  // ISO 128: dashes 12 d

  StyleOptions tech;
  tech.enabled = true;
  tech.per_mesh[1] = style_preset("technical");
  s = hidden_strokes({p}, styles_in_px(tech, 0.05));
  EXPECT_NEAR(s[0].width, 0.25 / 0.05, 1e-12);  // 0.25 mm at 0.05 mm / px
}

}  // namespace
}  // namespace inkline
