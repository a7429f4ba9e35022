#include "particles/propagate_phase.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "particles/phase.h"
#include "particles/segment_grid.h"

namespace inkline {
namespace {

const EdgePhase* find_edge(const std::vector<EdgePhase>& v, uint32_t edge) {
  auto it = std::lower_bound(v.begin(), v.end(), edge,
                             [](const EdgePhase& e, uint32_t x) { return e.edge < x; });
  return it != v.end() && it->edge == edge ? &*it : nullptr;
}


// PhaseCarry::Image: each particle from the nearest point of the paths drawn the frame
// before, on screen.
PropagatedPhases carry_on_screen(std::vector<Particle>& now, const ParticleState& previous,
                                 const ParticleOptions& opt) {
  PropagatedPhases out;
  // The former paths' pieces, in a grid of cells search_px wide.
  struct Piece {
    double ha, hb;  // unwrapped phases at its ends
    uint32_t path;
  };
  std::vector<Piece> pieces;
  std::vector<glm::dvec2> from, to;
  for (uint32_t i = 0; i < previous.paths.size(); ++i) {
    const Path& path = previous.paths[i];
    if (path.phase.empty()) continue;
    const size_t n = path.points.size();
    for (size_t v = 1; v < path.phase.size(); ++v) {
      const glm::dvec2 a = path.points[v - 1], b = path.points[v % n];
      if (!(glm::length(b - a) > 0.0)) continue;
      pieces.push_back({path.phase[v - 1], path.phase[v], i});
      from.push_back(a), to.push_back(b);
    }
  }
  const SegmentGrid grid(from, to, std::max(opt.search_px, 1.0));
  const double cos_similar = std::cos(radians(opt.similar_direction_deg));
  struct Near {
    double dist, h;
    uint32_t path;
  };
  std::vector<Near> near;
  for (Particle& p : now) {
    if (p.period <= 0.0) continue;
    near.clear();
    grid.near(p.a, [&](uint32_t k) {
      const Piece& q = pieces[k];
      const glm::dvec2 d = to[k] - from[k];
      const double len = glm::length(d);
      const double along = glm::dot(d / len, p.dir);
      if (previous.paths[q.path].mesh != p.mesh || std::abs(along) < cos_similar) return;
      const double u = std::clamp(glm::dot(p.a - from[k], d) / (len * len), 0.0, 1.0);
      const double dist = glm::length(p.a - (from[k] + d * u));
      if (dist >= opt.search_px) return;
      const double h = q.ha + (q.hb - q.ha) * u;
      near.push_back({dist, phase::norm(along > 0.0 ? h : -h, p.period), q.path});
    });
    if (near.empty()) continue;
    // The nearest point of each former path, nearest paths first (ties: the earlier path).
    std::sort(near.begin(), near.end(), [](const Near& x, const Near& y) {
      return x.path != y.path ? x.path < y.path : x.dist < y.dist;
    });
    near.erase(std::unique(near.begin(), near.end(), [](const Near& x, const Near& y) { return x.path == y.path; }),
               near.end());
    std::stable_sort(near.begin(), near.end(), [](const Near& x, const Near& y) { return x.dist < y.dist; });
    for (size_t k = 0; k < near.size() && k < Particle::kMaxCarried; ++k) p.carried.push_back(near[k].h);
    p.has_phase = true;
    p.phase = p.phase_before = p.carried[0];
    p.source = Particle::Source::Carried;
    ++out.carried;
  }
  return out;
}

}  // namespace

PropagatedPhases propagate_phase(ParticleCover& cover, const IdImage* id_image,
                                 const ParticleState& previous, const ParticleOptions& opt) {
  std::vector<Particle>& now = cover.particles;
  if (opt.carry != PhaseCarry::Edge) return carry_on_screen(now, previous, opt);  // Image, Centres
  PropagatedPhases out;

  // Edges drawn now keep their own phase.
  std::vector<uint32_t> drawn;
  drawn.reserve(now.size());
  for (Particle& p : now) {
    drawn.push_back(p.edge);
    if (p.period <= 0.0) continue;
    const EdgePhase* e = find_edge(previous.edge_phases, p.edge);
    if (!e || e->forward != p.forward || e->period != p.period) continue;
    p.has_phase = true;
    p.phase = p.phase_before = phase::norm(e->phase + p.origin_offset_px, p.period);
    p.source = Particle::Source::Carried;
    ++out.carried;
  }
  std::sort(drawn.begin(), drawn.end());

  // Former particles whose edge is gone pass their phase on (suggestions at the recipient
  // edge's beginning, in the order the former particles come).
  struct Suggestion {
    uint32_t particle;  // the recipient particle of this frame
    double h;           // phase at its edge's beginning
  };
  std::vector<Suggestion> suggestions;
  if (!id_image) return out;
  const IdImage& img = *id_image;
  const double cos_similar = std::cos(radians(opt.similar_direction_deg));
  const glm::dvec2 to_id(img.scale_x, img.scale_y);
  const double reach = opt.search_px * std::max(img.scale_x, img.scale_y);  // [ID px]
  for (const Particle& old : previous.particles) {
    if (!old.has_phase || old.period <= 0.0) continue;
    if (std::binary_search(drawn.begin(), drawn.end(), old.edge)) continue;
    const glm::dvec2 dir = old.direction();
    if (dir == glm::dvec2(0.0)) continue;
    ++out.searches;
    const glm::dvec2 mid = (old.a + old.b) * 0.5;
    const double h_mid = phase::norm(old.phase + old.length() * 0.5, old.period);
    const glm::dvec2 m = mid * to_id, n(-dir.y, dir.x);
    const int steps = int(std::ceil(reach));
    bool found = false;
    for (int k = 0; k <= steps && !found; ++k)
      for (int side : {1, -1}) {
        if (k == 0 && side < 0) continue;
        const glm::dvec2 c = m + n * double(k * side);
        const int x = int(std::floor(c.x)), y = int(std::floor(c.y));
        if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
        const int32_t l = cover.label[size_t(y) * size_t(img.width) + size_t(x)];
        if (l < 0) continue;
        const Particle& to = now[size_t(l)];
        if (to.mesh != old.mesh || to.kind != old.kind || to.period != old.period ||
            to.source == Particle::Source::Carried || glm::dot(to.direction(), dir) < cos_similar)
          continue;
        // The point met, on the recipient's line: its phase is the one at the old middle.
        const double u = glm::dot(c / to_id - to.a, to.direction());
        suggestions.push_back({uint32_t(l), phase::norm(h_mid - u - to.origin_offset_px, to.period)});
        found = true;
        break;
      }
    out.found += found;
  }

  // Each recipient edge: the average of what it was given (§5), at its beginning; then its
  // particles' phases at their beginnings.
  std::stable_sort(suggestions.begin(), suggestions.end(), [&](const Suggestion& x, const Suggestion& y) {
    return now[x.particle].edge < now[y.particle].edge;
  });
  std::vector<uint32_t> by_edge(now.size());  // particle indices, by edge
  for (size_t i = 0; i < now.size(); ++i) by_edge[i] = uint32_t(i);
  std::stable_sort(by_edge.begin(), by_edge.end(),
                   [&](uint32_t x, uint32_t y) { return now[x].edge < now[y].edge; });
  for (size_t i = 0; i < suggestions.size();) {
    const uint32_t edge = now[suggestions[i].particle].edge;
    const double P = now[suggestions[i].particle].period;
    std::vector<phase::Weighted> hs;
    size_t j = i;
    for (; j < suggestions.size() && now[suggestions[j].particle].edge == edge; ++j)
      hs.push_back({suggestions[j].h, 1.0});
    const double h_edge = phase::avg(hs, P);
    auto first = std::lower_bound(by_edge.begin(), by_edge.end(), edge,
                                  [&](uint32_t x, uint32_t e) { return now[x].edge < e; });
    for (auto it = first; it != by_edge.end() && now[*it].edge == edge; ++it)
      if (Particle& p = now[*it]; p.source == Particle::Source::None && p.period == P) {
        p.has_phase = true;
        p.phase = p.phase_before = phase::norm(h_edge + p.origin_offset_px, P);
        p.source = Particle::Source::Propagated;
        ++out.propagated;
      }
    i = j;
  }
  return out;
}

}  // namespace inkline
