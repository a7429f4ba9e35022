#pragma once
// Computing the phase values along a stroke (Bourdev §6.5).
#include <optional>
#include <vector>

#include "core/path.h"
#include "particles/link_particles.h"
#include "particles/particles.h"

namespace inkline {

struct StrokePhaseOptions {
  bool stretching = false;  // §6.5.2; else non-stretching, §6.5.1
  double elasticity = 0.5;  // [1], in [0, 1)
};

/// §6.5 on knots along a stroke: the particles at arc lengths d (non-decreasing, from the
/// stroke's beginning [output px]) with phases h (none where undefined), period P. Returns
/// the new phases h'_i, unwrapped (non-decreasing: each piece advances by its arc length
/// when non-stretching, else by pdist between the new phases, kept within [1/2, 2] × its arc
/// length so that the period stays within [P/2, 2P]):
///  - non-stretching (§6.5.1): h'_0 = avg over defined i of norm(h_i − d_i), h'_i =
///    norm(h'_0 + d_i); no defined phase at all starts at 0;
///  - stretching (§6.5.2): h'_i = avg(lc_i, elasticity, tc_i, 1 − elasticity) with tc_i
///    (h_i, else interpolated with pdist between the nearest defined knots, else carried by
///    arc length from the nearest one) and lc_i (the neighbours k = ±1, ±2 evaluated at i,
///    weights 1 / d²).
std::vector<double> knot_phases(const std::vector<double>& d,
                                const std::vector<std::optional<double>>& h, double P,
                                const StrokePhaseOptions& opt = {});

/// §6.5 on a stroke of linked particles s whose polyline is path (vertex i the beginning of
/// particle i, stroke_path()): writes h'_i into the particles (has_phase) and returns the
/// phase at each vertex of path, unwrapped (a ring has one more, at its return to the first
/// vertex).
std::vector<double> stroke_phase(const ParticleStroke& s, const Path& path,
                                 std::vector<Particle>& particles, double P,
                                 const StrokePhaseOptions& opt = {});

}  // namespace inkline
