#include "particles/particle_paths.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "core/timer.h"
#include "particles/centre_phase.h"
#include "particles/link_particles.h"
#include "particles/phase.h"
#include "particles/propagate_phase.h"
#include "particles/segment_grid.h"
#include "particles/stroke_phase.h"

namespace inkline {
namespace {

/// PhaseCarry::Centres: particles farther than this from every path the centres did not
/// phase are not needed (path_phase takes those within 1 px of a path).
constexpr double kNearPathPx = 2.0;  // [output px]

// The stats: the pattern's period on screen along the paths (length-weighted mean and
// spread), and how far the carried phases moved.
void period_figures(const std::vector<Path>& paths, const std::vector<Particle>& particles,
                    const PeriodOf& period_of, ParticlePaths& out) {
  double w_sum = 0.0, p_sum = 0.0, p2_sum = 0.0;
  for (const Path& path : paths) {
    if (path.phase.empty()) continue;
    const double P = period_of(path.mesh, path.kind);
    for (size_t v = 1; v < path.phase.size(); ++v) {
      const double len = glm::length(path.points[v % path.points.size()] - path.points[v - 1]);
      const double step = path.phase[v] - path.phase[v - 1];
      if (!(len > 0.0 && step > 0.0)) continue;
      const double local = P * len / step;
      w_sum += len, p_sum += len * local, p2_sum += len * local * local;
    }
  }
  if (w_sum > 0.0) {
    out.period_mean_px = p_sum / w_sum;
    out.period_spread_px = std::sqrt(std::max(0.0, p2_sum / w_sum - out.period_mean_px * out.period_mean_px));
  }
  double change_sum = 0.0;
  size_t changed = 0;
  for (const Particle& p : particles)
    if (p.source == Particle::Source::Carried) {
      change_sum += std::abs(phase::diff(p.phase_before, p.phase, p.period));
      ++changed;
    }
  out.phase_change_px = changed ? change_sum / double(changed) : 0.0;
}

// What the next frame starts from: the particles (without their adjacency and candidate
// phases), per edge the average of its particles' phases at its beginning, and the paths
// drawn with a phase.
ParticleState next_state(std::vector<Particle> particles, const std::vector<Path>& paths) {
  ParticleState state;
  for (Particle& p : particles) {
    p.adjacent.clear(), p.adjacent.shrink_to_fit();
    p.carried.clear(), p.carried.shrink_to_fit();
  }
  std::vector<uint32_t> order(particles.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = uint32_t(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return particles[a].edge < particles[b].edge; });
  for (size_t i = 0; i < order.size();) {
    const Particle& first = particles[order[i]];
    std::vector<phase::Weighted> hs;
    size_t j = i;
    for (; j < order.size() && particles[order[j]].edge == first.edge; ++j) {
      const Particle& p = particles[order[j]];
      if (p.period == first.period && p.forward == first.forward && p.has_phase)
        hs.push_back({phase::norm(p.phase - p.origin_offset_px, p.period), 1.0});
    }
    if (first.period > 0.0 && !hs.empty())
      state.edge_phases.push_back({first.edge, first.forward, first.period, phase::avg(hs, first.period)});
    i = j;
  }
  state.particles = std::move(particles);
  for (const Path& path : paths)
    if (!path.phase.empty()) state.paths.push_back(path);
  return state;
}

// The bounding box of each flagged path in ID-image pixels, kNearPathPx wider all round.
std::vector<glm::ivec4> path_windows(const std::vector<Path>& paths, const std::vector<uint8_t>& flagged,
                                     const IdImage& img) {
  std::vector<glm::ivec4> out;
  const glm::dvec2 scale(img.scale_x, img.scale_y);  // output px -> ID px
  for (size_t i = 0; i < paths.size(); ++i) {
    if (!flagged[i] || paths[i].points.empty()) continue;
    glm::dvec2 lo = paths[i].points[0], hi = lo;
    for (const glm::dvec2& p : paths[i].points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    lo = (lo - kNearPathPx) * scale - 1.0, hi = (hi + kNearPathPx) * scale + 1.0;
    out.emplace_back(int(std::floor(lo.x)), int(std::floor(lo.y)), int(std::ceil(hi.x)), int(std::ceil(hi.y)));
  }
  return out;
}

// Keeps of the cover's particles those whose middle lies within kNearPathPx of a flagged
// path (the particles path_phase can give those paths' phases from). The label image no
// longer matches the particles and is cleared.
void near_paths(ParticleCover& cover, const std::vector<Path>& paths, const std::vector<uint8_t>& flagged) {
  std::vector<glm::dvec2> a, b;
  for (size_t i = 0; i < paths.size(); ++i) {
    if (!flagged[i]) continue;
    const Path& p = paths[i];
    for (size_t v = 1; v <= p.points.size(); ++v) {
      if (v == p.points.size() && !p.closed) break;
      a.push_back(p.points[v - 1]), b.push_back(p.points[v % p.points.size()]);
    }
  }
  cover.label.clear();
  if (a.empty()) {
    cover.particles.clear();
    return;
  }
  const SegmentGrid grid(a, b, kNearPathPx);
  std::vector<Particle> kept;
  for (Particle& p : cover.particles) {
    const glm::dvec2 m = (p.a + p.b) * 0.5;
    bool near = false;
    grid.near(m, [&](uint32_t k) { near = near || distance_to_segment(m, a[k], b[k]) <= kNearPathPx; });
    if (near) kept.push_back(std::move(p));
  }
  cover.particles = std::move(kept);
}

}  // namespace

ParticlePaths particle_paths(const IdImage* img, const std::vector<Segment>& segments,
                             const MeshGeometry& g, const Camera& cam,
                             const std::vector<FeatureEdge>& features, const PeriodOf& period_of,
                             const PeriodOf& half_of, const ParticleState& previous, const ParticleOptions& opt,
                             std::vector<Path>* linked_paths) {
  ParticlePaths out;
  Timer t;
  const StrokePhaseOptions sp{opt.stretching, opt.elasticity};
  // PhaseCarry::Centres: the centres first; the particles then phase only the paths no
  // centre reached (and are covered only when there are such paths).
  const bool centres = linked_paths && opt.carry == PhaseCarry::Centres && !opt.stretching && opt.settle == 0.0;
  std::vector<uint8_t> left;  // Centres: the periodic paths the centres did not phase
  if (centres) {
    const CentrePhaseStats centred = centre_phase(*linked_paths, previous.paths, period_of, half_of, opt);
    out.centres = centred.centres;
    out.centres_carried = centred.carried;
    out.centres_inserted = centred.inserted;
    out.centres_joined = centred.joined;
    out.centres_cut_paths = centred.cut_paths;
    out.ms.emplace_back("particles.centre_phase", t.ms());
    left.assign(linked_paths->size(), 0);
    for (size_t i = 0; i < left.size(); ++i) {
      const Path& path = (*linked_paths)[i];
      left[i] = path.phase.empty() && path.points.size() >= 2 && period_of(path.mesh, path.kind) > 0.0;
    }
  }
  const bool any_left = std::find(left.begin(), left.end(), 1) != left.end();

  t.restart();
  ParticleCover cover;
  if (!centres || any_left) {
    std::vector<glm::ivec4> windows;  // Centres: around the paths left [ID px]
    if (centres && img) windows = path_windows(*linked_paths, left, *img);
    if (img) cover = cover_particles(*img, g, cam, features, period_of, opt, /*for_strokes=*/!linked_paths,
                                     centres ? &windows : nullptr);
    else cover.particles = segment_particles(segments, g, cam, period_of, opt);
    if (centres) near_paths(cover, *linked_paths, left);
  }
  out.ms.emplace_back("particles.cover", t.ms());
  out.particles = cover.particles.size();
  out.short_dropped = cover.short_dropped;
  out.short_length_px = cover.short_length_px;

  t.restart();
  if (!cover.particles.empty()) {
    const PropagatedPhases given = propagate_phase(cover, img, previous, opt);
    out.carried = given.carried;
    out.propagated = given.propagated;
  }
  out.ms.emplace_back("particles.phase", t.ms());

  t.restart();
  std::vector<Particle>& particles = cover.particles;
  if (linked_paths) {
    if (!centres || any_left) {
      const PathPhaseStats phased = path_phase(*linked_paths, particles, period_of, sp, opt, centres ? &left : nullptr);
      out.claimed = phased.claimed;
      out.cut_paths = phased.cut_paths;
    }
    out.ms.emplace_back("particles.path_phase", t.ms());
  } else {
    const LinkedParticles linked = link_particles(particles, g, previous, opt);
    out.fast_links = linked.fast_links;
    out.weighted_links = linked.weighted_links;
    out.ms.emplace_back("particles.link", t.ms());
    t.restart();
    out.paths.reserve(linked.strokes.size());
    for (const ParticleStroke& s : linked.strokes) {
      Path path = stroke_path(s, particles);
      const double P = particles[s.particles[0]].period;
      if (P > 0.0) path.phase = stroke_phase(s, path, particles, P, sp);
      out.paths.push_back(std::move(path));
    }
    out.ms.emplace_back("particles.stroke_phase", t.ms());
  }
  t.restart();
  period_figures(linked_paths ? *linked_paths : out.paths, particles, period_of, out);
  out.state = next_state(std::move(particles), linked_paths ? *linked_paths : out.paths);
  out.ms.emplace_back("particles.state", t.ms());
  return out;
}

}  // namespace inkline
