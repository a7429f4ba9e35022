#include "particles/stroke_phase.h"

#include <algorithm>
#include <cmath>

#include "particles/phase.h"

namespace inkline {
namespace {

/// A stretching stroke's pattern period stays within [P / this, P × this].
constexpr double kMaxStretch = 2.0;  // [1]
/// lc_i's weights 1 / d²: distances below this count as this (two particles beginning at
/// one point would otherwise weigh infinitely).
constexpr double kMinWeightDistancePx = 0.25;  // [output px]

}  // namespace

std::vector<double> knot_phases(const std::vector<double>& d,
                                const std::vector<std::optional<double>>& h, double P,
                                const StrokePhaseOptions& opt) {
  const size_t n = d.size();
  std::vector<double> hp(n);  // h'_i, normalized
  if (n == 0) return hp;
  const bool any = std::any_of(h.begin(), h.end(), [](const auto& x) { return x.has_value(); });
  if (!opt.stretching || !any) {  // §6.5.1
    std::vector<phase::Weighted> at0;
    for (size_t i = 0; i < n; ++i)
      if (h[i]) at0.push_back({phase::norm(*h[i] - d[i], P), 1.0});
    const double h0 = at0.empty() ? 0.0 : phase::avg(at0, P);
    for (size_t i = 0; i < n; ++i) hp[i] = phase::norm(h0 + d[i], P);
  } else {  // §6.5.2
    std::vector<double> tc(n);
    std::vector<ptrdiff_t> before(n, -1), after(n, -1);  // nearest defined knot on each side
    for (ptrdiff_t i = 0, last = -1; i < ptrdiff_t(n); ++i) {
      if (h[size_t(i)]) last = i;
      before[size_t(i)] = last;
    }
    for (ptrdiff_t i = ptrdiff_t(n) - 1, next = -1; i >= 0; --i) {
      if (h[size_t(i)]) next = i;
      after[size_t(i)] = next;
    }
    for (size_t i = 0; i < n; ++i) {
      if (h[i]) {
        tc[i] = *h[i];
      } else if (before[i] >= 0 && after[i] >= 0) {
        const size_t p = size_t(before[i]), q = size_t(after[i]);
        const double dpq = d[q] - d[p];
        const double f = dpq > 0.0 ? (d[i] - d[p]) / dpq : 0.0;
        tc[i] = phase::norm(*h[p] + phase::pdist(*h[p], *h[q], dpq, P) * f, P);
      } else {  // only one side has a defined phase: carried by arc length
        const size_t c = size_t(before[i] >= 0 ? before[i] : after[i]);
        tc[i] = phase::norm(*h[c] + (d[i] - d[c]), P);
      }
    }
    for (size_t i = 0; i < n; ++i) {
      std::vector<phase::Weighted> near;
      for (int k : {-1, 1, -2, 2}) {
        const ptrdiff_t j = ptrdiff_t(i) + k;
        if (j < 0 || j >= ptrdiff_t(n)) continue;
        const double dji = d[i] - d[size_t(j)];
        const double dist = std::max(std::abs(dji), kMinWeightDistancePx);
        near.push_back({phase::norm(tc[size_t(j)] + dji, P), 1.0 / (dist * dist)});
      }
      const double lc = near.empty() ? tc[i] : phase::avg(near, P);
      hp[i] = phase::avg(lc, opt.elasticity, tc[i], 1.0 - opt.elasticity, P);
    }
  }
  // Unwrapped.
  std::vector<double> out(n);
  out[0] = hp[0];
  for (size_t i = 1; i < n; ++i) {
    const double len = d[i] - d[i - 1];
    double step = len;
    if (opt.stretching && any)
      step = std::clamp(phase::pdist(hp[i - 1], hp[i], len, P), len / kMaxStretch, len * kMaxStretch);
    out[i] = out[i - 1] + step;
  }
  return out;
}

std::vector<double> stroke_phase(const ParticleStroke& s, const Path& path,
                                 std::vector<Particle>& particles, double P,
                                 const StrokePhaseOptions& opt) {
  const size_t n = s.particles.size();
  const size_t nv = path.points.size() + (path.closed ? 1 : 0);
  std::vector<double> d(nv, 0.0);  // vertex v = the beginning of particle v; d[n] the end
  for (size_t v = 1; v < nv; ++v)
    d[v] = d[v - 1] + glm::length(path.points[v % path.points.size()] - path.points[v - 1]);
  std::vector<std::optional<double>> h(n);
  for (size_t i = 0; i < n; ++i)
    if (const Particle& p = particles[s.particles[i]]; p.has_phase) h[i] = p.phase;
  std::vector<double> out = knot_phases(std::vector<double>(d.begin(), d.begin() + ptrdiff_t(n)), h, P, opt);
  for (size_t v = n; v < nv; ++v) out.push_back(out.back() + (d[v] - d[v - 1]));  // the last particle's end
  for (size_t i = 0; i < n; ++i) {
    particles[s.particles[i]].has_phase = true;
    particles[s.particles[i]].phase = phase::norm(out[i], P);
  }
  return out;
}

}  // namespace inkline
