#include "animate/interpolate.h"

#include <algorithm>
#include <cmath>

#include <glm/ext/quaternion_exponential.hpp>

#include "core/math.h"
#include "core/tolerances.h"

namespace inkline::animate {
namespace {

// The segment of keys holding t: the index i of its first key and the fraction u of the way
// to key i + 1 (i = last key and u = 0 at or after it; i = 0, u = 0 at or before the first).
template <class T>
std::pair<size_t, double> segment(const std::vector<Key<T>>& keys, double t) {
  if (keys.size() == 1 || t <= keys.front().frame) return {0, 0.0};
  if (t >= keys.back().frame) return {keys.size() - 1, 0.0};
  const auto next = std::upper_bound(keys.begin(), keys.end(), t,
                                     [](double x, const Key<T>& k) { return x < k.frame; });
  const size_t i = size_t(next - keys.begin()) - 1;
  return {i, (t - keys[i].frame) / double(keys[i + 1].frame - keys[i].frame)};
}

// Catmull–Rom tangent at key i [value per frame], one-sided at the ends.
template <class T>
T tangent(const std::vector<Key<T>>& k, size_t i) {
  const size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, k.size() - 1);
  return (k[b].value - k[a].value) / double(k[b].frame - k[a].frame);
}

template <class T>
T sample_values(const std::vector<Key<T>>& keys, double t, Interpolation mode) {
  const auto [i, u] = segment(keys, t);
  if (u == 0.0) return keys[i].value;
  const T& p0 = keys[i].value;
  const T& p1 = keys[i + 1].value;
  if (mode == Interpolation::Linear) return p0 + (p1 - p0) * u;
  const double h = double(keys[i + 1].frame - keys[i].frame);
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  return p0 * h00 + tangent(keys, i) * (h10 * h) + p1 * h01 + tangent(keys, i + 1) * (h11 * h);
}

// The shortest rotation carrying unit a onto unit b; about any axis perpendicular to a when
// they are opposite.
glm::dquat arc(glm::dvec3 a, glm::dvec3 b) {
  const double c = glm::clamp(glm::dot(a, b), -1.0, 1.0);
  glm::dvec3 axis = glm::cross(a, b);
  if (glm::length(axis) < tol::kParallelSine) {
    if (c > 0.0) return glm::dquat(1.0, 0.0, 0.0, 0.0);
    axis = glm::cross(a, std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
  }
  return glm::angleAxis(std::acos(c), glm::normalize(axis));
}

// Rotations keyed at frames, made consecutive-hemisphere consistent, interpolated.
glm::dquat sample_quats(const std::vector<int>& frames, std::vector<glm::dquat> q, double t,
                        Interpolation mode) {
  for (size_t i = 1; i < q.size(); ++i)
    if (glm::dot(q[i - 1], q[i]) < 0.0) q[i] = -q[i];
  std::vector<Key<double>> index;  // the segment lookup of the frames
  for (size_t i = 0; i < frames.size(); ++i) index.push_back({frames[i], double(i)});
  const auto [i, u] = segment(index, t);
  if (u == 0.0) return q[i];
  if (mode == Interpolation::Linear) return glm::slerp(q[i], q[i + 1], u);
  const glm::dquat s0 = i == 0 ? q[i] : squad_control(q[i - 1], q[i], q[i + 1]);
  const glm::dquat s1 = i + 2 >= q.size() ? q[i + 1] : squad_control(q[i], q[i + 1], q[i + 2]);
  return glm::normalize(squad(q[i], q[i + 1], s0, s1, u));
}

}  // namespace

double sample(const std::vector<Key<double>>& keys, double t, Interpolation mode) {
  return sample_values(keys, t, mode);
}

glm::dvec3 sample(const std::vector<Key<glm::dvec3>>& keys, double t, Interpolation mode) {
  return sample_values(keys, t, mode);
}

glm::dquat squad(const glm::dquat& q1, const glm::dquat& q2, const glm::dquat& s1,
                 const glm::dquat& s2, double h) {
  return glm::slerp(glm::slerp(q1, q2, h), glm::slerp(s1, s2, h), 2.0 * h * (1.0 - h));
}

glm::dquat squad_control(const glm::dquat& prev, const glm::dquat& q, const glm::dquat& next) {
  const glm::dquat inv = glm::inverse(q);
  return q * glm::exp((glm::log(inv * next) + glm::log(inv * prev)) * -0.25);
}

glm::dvec3 sample_direction(const std::vector<Key<glm::dvec3>>& keys, double t, Interpolation mode) {
  const glm::dvec3 d0 = glm::normalize(keys.front().value);
  std::vector<int> frames;
  std::vector<glm::dquat> q;
  glm::dquat acc(1.0, 0.0, 0.0, 0.0);  // carries d0 onto the current key's direction
  glm::dvec3 prev = d0;
  for (const Key<glm::dvec3>& k : keys) {
    const glm::dvec3 d = glm::normalize(k.value);
    acc = arc(prev, d) * acc;
    prev = d;
    frames.push_back(k.frame);
    q.push_back(acc);
  }
  return glm::normalize(sample_quats(frames, q, t, mode) * d0);
}

glm::dquat sample_rotation(const std::vector<Key<Rotation>>& keys, double t, Interpolation mode) {
  // The axis of the first key that turns; keys of 0° turn about any axis and agree with it.
  const auto turning = std::find_if(keys.begin(), keys.end(), [](const Key<Rotation>& k) { return k.value.deg != 0.0; });
  const glm::dvec3 axis = glm::normalize((turning == keys.end() ? keys.front() : *turning).value.axis);
  auto same_axis = [&](const Rotation& r) {
    const glm::dvec3 a = glm::normalize(r.axis);
    return r.deg == 0.0 || (glm::length(glm::cross(a, axis)) < tol::kParallelSine && glm::dot(a, axis) > 0.0);
  };
  const bool one_axis = std::all_of(keys.begin(), keys.end(), [&](const Key<Rotation>& k) { return same_axis(k.value); });
  if (one_axis) {
    std::vector<Key<double>> angle;
    for (const Key<Rotation>& k : keys) angle.push_back({k.frame, k.value.deg});
    return glm::angleAxis(radians(sample(angle, t, mode)), axis);
  }
  std::vector<int> frames;
  std::vector<glm::dquat> q;
  for (const Key<Rotation>& k : keys) {
    frames.push_back(k.frame);
    q.push_back(glm::angleAxis(radians(k.value.deg), glm::normalize(k.value.axis)));
  }
  return sample_quats(frames, q, t, mode);
}

}  // namespace inkline::animate
