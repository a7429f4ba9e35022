#pragma once
// The value of a keyframed channel at a frame (docs/scene-format.md, "<animation>"): numbers
// and points between their keys linearly or along a cubic Hermite curve with Catmull–Rom
// tangents; directions and rotations as rotations, by slerp or by Shoemake's squad. Before
// the first key a channel holds the first key's value, after the last the last's.
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "options/animation.h"

namespace inkline::animate {

/// A channel of numbers or points at frame t. keys: sorted by frame, frames distinct, at
/// least one. Smooth: through every key, the velocity at key i being
/// (p[i+1] − p[i−1]) / (t[i+1] − t[i−1]) (one-sided at the first and last key).
double sample(const std::vector<Key<double>>& keys, double t, Interpolation mode);
glm::dvec3 sample(const std::vector<Key<glm::dvec3>>& keys, double t, Interpolation mode);

/// A channel of directions (need not be unit; never zero) at frame t, as a unit vector. From
/// key to key the direction turns along the great circle between them (linear: at constant
/// angular speed), or along squad through the rotations that carry the first key's direction
/// to each later one (smooth), so it never shortens as a blend of vectors would.
glm::dvec3 sample_direction(const std::vector<Key<glm::dvec3>>& keys, double t, Interpolation mode);

/// A channel of rotations at frame t. When every key turns about one axis, the angle is
/// what interpolates (a number channel), so two keys may be any number of degrees apart
/// (0° to 720° is two turns); otherwise the rotations interpolate as quaternions, by slerp or
/// squad, the shorter way between consecutive keys.
glm::dquat sample_rotation(const std::vector<Key<Rotation>>& keys, double t, Interpolation mode);

/// Shoemake's squad of q1, q2 with inner control points s1, s2 at h ∈ [0, 1].
glm::dquat squad(const glm::dquat& q1, const glm::dquat& q2, const glm::dquat& s1,
                 const glm::dquat& s2, double h);

/// The inner control point of squad at q between its neighbours prev and next:
/// q · exp(−(log(q⁻¹ next) + log(q⁻¹ prev)) / 4).
glm::dquat squad_control(const glm::dquat& prev, const glm::dquat& q, const glm::dquat& next);

}  // namespace inkline::animate
