#include "particles/path_phase.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "particles/phase.h"
#include "particles/segment_grid.h"

namespace inkline {
namespace {

/// A particle lies on a path when its middle is within this of it (particles and paths are
/// both on the edges' projections: they differ by the corrections' moves).
constexpr double kReachPx = 1.0;  // [output px]
/// §6.5 runs on bins of knots this share of the period long.
constexpr double kBinShare = 0.25;  // [1]
/// Cells of the grid the particles are found by.
constexpr double kCellPx = 2.0;  // [output px]

struct Knot {
  double s;      // arc length of the particle's beginning, projected on the path [output px]
  uint32_t particle;
  int sign;      // +1: the particle runs along the path; −1: against it
};

/// Two phases within this of each other agree (a path's consensus).
constexpr double kAgreePx = 1.0;  // [output px]
/// A knot whose every phase is farther than this share of the period from what the path's
/// consensus (or, stretching, its last knot) predicts has no phase for this path.
constexpr double kOutlierShare = 0.25;  // [1]

// Each knot's phase along the path: of the phases its particle brought (the former paths
// nearby), the one that agrees with the path. The path's consensus is the phase at its
// beginning most knots agree on (within kAgreePx); non-stretching, each knot takes the phase
// nearest the consensus; stretching, the one nearest what the knot before predicts.
std::vector<std::optional<double>> agreeing_phases(const std::vector<Knot>& knots,
                                                   const std::vector<Particle>& particles, double P,
                                                   bool stretching) {
  std::vector<std::vector<double>> options(knots.size());
  std::vector<std::pair<double, uint32_t>> at0;  // each option, evaluated at the path's beginning
  for (size_t k = 0; k < knots.size(); ++k) {
    const Particle& p = particles[knots[k].particle];
    if (!p.has_phase) continue;
    const std::vector<double> mine = p.carried.empty() ? std::vector<double>{p.phase} : p.carried;
    for (double c : mine) {
      options[k].push_back(phase::norm(knots[k].sign * c, P));
      at0.emplace_back(phase::norm(options[k].back() - knots[k].s, P), uint32_t(k));
    }
  }
  std::vector<std::optional<double>> h(knots.size());
  if (at0.empty()) return h;
  // The densest window of width 2 kAgreePx on the circle of the period.
  std::sort(at0.begin(), at0.end());
  size_t best_i = 0, best_n = 0;
  // Two pointers over the options unwrapped round the circle: the window [i, j] (j may pass
  // the end, wrapping) holds the options within 2 kAgreePx after option i.
  const size_t m = at0.size();
  for (size_t i = 0, j = 0; i < m; ++i) {
    j = std::max(j, i);
    while (j + 1 - i < m && phase::norm(at0[(j + 1) % m].first - at0[i].first, P) <= 2.0 * kAgreePx) ++j;
    if (j + 1 - i > best_n) best_n = j + 1 - i, best_i = i;
  }
  std::vector<phase::Weighted> window;
  for (size_t k = 0; k < best_n; ++k) window.push_back({at0[(best_i + k) % m].first, 1.0});
  const double consensus = phase::avg(window, P);

  const double outlier = kOutlierShare * P;
  std::optional<double> last;
  double last_s = 0.0;
  for (size_t k = 0; k < knots.size(); ++k) {
    if (options[k].empty()) continue;
    const double want = stretching && last ? phase::norm(*last + (knots[k].s - last_s), P)
                                           : phase::norm(consensus + knots[k].s, P);
    double pick = options[k][0], off = std::abs(phase::diff(want, pick, P));
    for (double c : options[k])
      if (const double o = std::abs(phase::diff(want, c, P)); o < off) pick = c, off = o;
    if (off > outlier) continue;
    h[k] = pick;
    last = pick, last_s = knots[k].s;
  }
  return h;
}

}  // namespace

PathPhaseStats path_phase(std::vector<Path>& paths, std::vector<Particle>& particles,
                          const PeriodOf& period_of, const StrokePhaseOptions& sp,
                          const ParticleOptions& opt) {
  PathPhaseStats out;
  std::vector<uint32_t> seen(particles.size(), 0);  // stamp: 1 + the path that met it last
  std::vector<uint8_t> claimed(particles.size(), 0);
  const double cos_similar = std::cos(radians(opt.similar_direction_deg));

  // The particles by the grid cells their span passes.
  std::vector<glm::dvec2> from(particles.size()), to(particles.size());
  for (size_t i = 0; i < particles.size(); ++i) from[i] = particles[i].a, to[i] = particles[i].b;
  const SegmentGrid grid(from, to, kCellPx);

  for (size_t pi = 0; pi < paths.size(); ++pi) {
    Path& path = paths[pi];
    const double P = period_of(path.mesh, path.kind);
    if (!(P > 0.0) || path.points.size() < 2) continue;
    std::vector<glm::dvec2> q = path.points;
    if (path.closed) q.push_back(q[0]);
    std::vector<double> S(q.size(), 0.0);
    for (size_t i = 1; i < q.size(); ++i) S[i] = S[i - 1] + glm::length(q[i] - q[i - 1]);

    // The particles along it: within kReachPx of a piece, in a similar direction either way.
    std::vector<Knot> knots;
    for (size_t i = 1; i < q.size(); ++i) {
      const double len = S[i] - S[i - 1];
      if (!(len > 0.0)) continue;
      const glm::dvec2 t = (q[i] - q[i - 1]) / len;
      const int steps = 1 + int(std::ceil(len / grid.cell()));
      for (int k = 0; k <= steps; ++k)
        grid.near(q[i - 1] + t * (len * k / steps), [&](uint32_t l) {
          if (seen[l] == pi + 1) return;
          const Particle& p = particles[l];
          if (p.mesh != path.mesh || p.period != P) return;
          const double along = glm::dot(p.dir, t);
          if (std::abs(along) < cos_similar) return;
          // The particle's middle within reach of this piece.
          const glm::dvec2 m = (p.a + p.b) * 0.5;
          const double u = std::clamp(glm::dot(m - q[i - 1], t), 0.0, len);
          if (glm::length(m - (q[i - 1] + t * u)) > kReachPx) return;
          seen[l] = uint32_t(pi + 1);
          knots.push_back({S[i - 1] + glm::dot(p.a - q[i - 1], t), l, along > 0.0 ? 1 : -1});
        });
    }
    std::stable_sort(knots.begin(), knots.end(), [](const Knot& a, const Knot& b) { return a.s < b.s; });

    // The knots' phases chosen to agree, gathered in bins a quarter period long (§6.5 then
    // sees knots far enough apart for pdist to tell the pattern's stretch from their noise),
    // §6.5 on the bins, then the phase at each vertex: linear between bins.
    const std::vector<std::optional<double>> h = agreeing_phases(knots, particles, P, sp.stretching);
    std::vector<double> d;
    std::vector<std::optional<double>> hb;
    const double bin = P * kBinShare;
    for (size_t k = 0; k < knots.size();) {
      size_t e = k;
      double s_sum = 0.0;
      size_t defined = 0;
      for (; e < knots.size() && knots[e].s < knots[k].s + bin; ++e)
        if (h[e]) s_sum += knots[e].s, ++defined;
      if (defined == 0) {
        d.push_back(knots[k].s);
        hb.emplace_back();
      } else {
        const double s_mid = s_sum / double(defined);
        std::vector<phase::Weighted> at;
        for (size_t i = k; i < e; ++i)
          if (h[i]) at.push_back({phase::norm(*h[i] + (s_mid - knots[i].s), P), 1.0});
        d.push_back(s_mid);
        hb.emplace_back(phase::avg(at, P));
      }
      k = e;
    }
    std::vector<double> kp = knot_phases(d, hb, P, sp);
    // The carried phase settles toward the pattern started at the path's beginning (phase =
    // arc length, what a path without a frame before takes), a share of the way a frame.
    for (size_t j = 0; j < kp.size(); ++j) kp[j] += opt.settle * phase::diff(kp[j], d[j], P);
    auto phase_at = [&](double s) {  // the path's unwrapped phase at arc length s
      if (kp.empty()) return s;
      if (s <= d.front()) return kp.front() - (d.front() - s);
      if (s >= d.back()) return kp.back() + (s - d.back());
      const size_t j = size_t(std::upper_bound(d.begin(), d.end(), s) - d.begin()) - 1;
      const double span = d[j + 1] - d[j];
      return kp[j] + (kp[j + 1] - kp[j]) * (span > 0.0 ? (s - d[j]) / span : 0.0);
    };
    path.phase.resize(q.size());
    for (size_t v = 0; v < q.size(); ++v) path.phase[v] = phase_at(S[v]);
    // The particles take their phase back, where the path draws it.
    for (const Knot& k : knots) {
      if (claimed[k.particle]) continue;
      claimed[k.particle] = 1;
      ++out.claimed;
      particles[k.particle].has_phase = true;
      particles[k.particle].phase = phase::norm(k.sign * phase_at(k.s), P);
    }
  }
  return out;
}

}  // namespace inkline
