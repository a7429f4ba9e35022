// Keyframe interpolation: at the keys, between them, and rotations as rotations.
#include "animate/interpolate.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "core/math.h"

using namespace inkline;
using namespace inkline::animate;

namespace {

double angle_about(const glm::dquat& q, glm::dvec3 axis) {
  // The signed angle of q about axis [degrees], for q a rotation about that axis.
  const double a = 2.0 * std::atan2(glm::dot(glm::dvec3(q.x, q.y, q.z), glm::normalize(axis)), q.w);
  return degrees(a);
}

}  // namespace

TEST(interpolate, numbers_at_and_between_keys) {
  const std::vector<Key<double>> keys = {{1, 10.0}, {11, 30.0}, {21, 0.0}};
  for (Interpolation m : {Interpolation::Linear, Interpolation::Smooth}) {
    EXPECT_DOUBLE_EQ(sample(keys, 1, m), 10.0);
    EXPECT_DOUBLE_EQ(sample(keys, 11, m), 30.0);
    EXPECT_DOUBLE_EQ(sample(keys, 21, m), 0.0);
    EXPECT_DOUBLE_EQ(sample(keys, -5, m), 10.0);  // held before the first key
    EXPECT_DOUBLE_EQ(sample(keys, 99, m), 0.0);   // and after the last
  }
  EXPECT_DOUBLE_EQ(sample(keys, 6, Interpolation::Linear), 20.0);
  EXPECT_DOUBLE_EQ(sample(keys, 16, Interpolation::Linear), 15.0);
  // Smooth: the Catmull–Rom tangent at the middle key is (0 − 10) / 20 = −0.5 per frame, so
  // just after it the value falls at that rate, continuous across the key.
  const double before = sample(keys, 10.999, Interpolation::Smooth), after = sample(keys, 11.001, Interpolation::Smooth);
  EXPECT_NEAR((after - before) / 0.002, -0.5, 1e-3);
  // A single key is a constant.
  EXPECT_DOUBLE_EQ(sample(std::vector<Key<double>>{{5, 2.0}}, 100, Interpolation::Smooth), 2.0);
}

TEST(interpolate, points_linear_is_the_chord_smooth_passes_the_keys) {
  const std::vector<Key<glm::dvec3>> keys = {{0, {0, 0, 0}}, {10, {10, 0, 0}}, {20, {10, 10, 0}}};
  const glm::dvec3 lin = sample(keys, 5, Interpolation::Linear);
  EXPECT_EQ(lin, glm::dvec3(5, 0, 0));
  const glm::dvec3 smooth = sample(keys, 5, Interpolation::Smooth);
  EXPECT_NEAR(smooth.x, 5.0, 1.0);
  EXPECT_LT(smooth.y, 0.0);  // it swings out, to come into the corner with the next leg's speed
  EXPECT_EQ(sample(keys, 10, Interpolation::Smooth), glm::dvec3(10, 0, 0));
}

// The check: a rotation keyed 0° → 170° passes through 85° (not a blend of matrices).
TEST(interpolate, rotation_0_to_170_passes_through_85) {
  const std::vector<Key<Rotation>> keys = {{1, {{0, 0, 1}, 0.0}}, {11, {{0, 0, 1}, 170.0}}};
  for (Interpolation m : {Interpolation::Linear, Interpolation::Smooth})
    EXPECT_NEAR(angle_about(sample_rotation(keys, 6, m), {0, 0, 1}), 85.0, 1e-9);
  EXPECT_NEAR(angle_about(sample_rotation(keys, 3, Interpolation::Linear), {0, 0, 1}), 34.0, 1e-9);
  // About one axis, keys may be more than half a turn apart: 0° → 720° is two whole turns.
  const std::vector<Key<Rotation>> turns = {{0, {{0, 0, 1}, 0.0}}, {8, {{0, 0, 1}, 720.0}}};
  EXPECT_NEAR(angle_about(sample_rotation(turns, 1, Interpolation::Linear), {0, 0, 1}), 90.0, 1e-9);
  EXPECT_NEAR(angle_about(sample_rotation(turns, 3, Interpolation::Linear), {0, 0, 1}), 270.0, 1e-9);
}

// About different axes the rotations interpolate as quaternions: halfway is the rotation
// halfway along the shorter arc, and every sample is a unit rotation.
TEST(interpolate, rotations_about_different_axes_slerp_and_squad) {
  const std::vector<Key<Rotation>> keys = {
      {0, {{1, 0, 0}, 90.0}}, {10, {{0, 1, 0}, 90.0}}, {20, {{0, 0, 1}, 90.0}}};
  const glm::dquat a = glm::angleAxis(radians(90.0), glm::dvec3(1, 0, 0));
  const glm::dquat b = glm::angleAxis(radians(90.0), glm::dvec3(0, 1, 0));
  const glm::dquat half = sample_rotation(keys, 5, Interpolation::Linear);
  const glm::dquat want = glm::slerp(a, b, 0.5);
  EXPECT_NEAR(std::abs(glm::dot(half, want)), 1.0, 1e-12);
  for (double t = 0; t <= 20; t += 0.5) {
    EXPECT_NEAR(glm::length(sample_rotation(keys, t, Interpolation::Smooth)), 1.0, 1e-12) << t;
  }
  EXPECT_NEAR(std::abs(glm::dot(sample_rotation(keys, 10, Interpolation::Smooth), b)), 1.0, 1e-12);
}

// Directions turn along great circles: unit length all the way, and halfway between two
// perpendicular directions lies at 45° from both.
TEST(interpolate, directions_turn_as_rotations) {
  const std::vector<Key<glm::dvec3>> keys = {{0, {2, 0, 0}}, {10, {0, 3, 0}}};
  const glm::dvec3 mid = sample_direction(keys, 5, Interpolation::Linear);
  EXPECT_NEAR(glm::length(mid), 1.0, 1e-12);
  EXPECT_NEAR(mid.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(mid.y, std::sqrt(0.5), 1e-12);
  const std::vector<Key<glm::dvec3>> three = {{0, {1, 0, 0}}, {10, {0, 1, 0}}, {20, {0, 0, 1}}};
  for (double t = 0; t <= 20; t += 1) {
    const glm::dvec3 d = sample_direction(three, t, Interpolation::Smooth);
    EXPECT_NEAR(glm::length(d), 1.0, 1e-12);
  }
  EXPECT_NEAR(glm::length(sample_direction(three, 20, Interpolation::Smooth) - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
  // Opposite keys still turn (about some axis), at unit length.
  const std::vector<Key<glm::dvec3>> opposite = {{0, {1, 0, 0}}, {10, {-1, 0, 0}}};
  const glm::dvec3 o = sample_direction(opposite, 5, Interpolation::Linear);
  EXPECT_NEAR(glm::length(o), 1.0, 1e-12);
  EXPECT_NEAR(o.x, 0.0, 1e-12);
}
