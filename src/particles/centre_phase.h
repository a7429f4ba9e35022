#pragma once
// PhaseCarry::Centres (not in the paper; docs/accuracy.md, "Coherence"): the pattern's centres
// (a dash's middle, where a sine crosses its axis going up: phase k × P) carried from frame to
// frame as points on screen, each held where it was drawn as long as a line of its mesh and
// period runs within reach of it. The pattern is then no longer one phase per path but one
// place per centre: a path that meets what the frame before drew as several paths keeps every
// centre they drew, and a centre survives its path ending, joining or breaking nearby.
#include <cstddef>
#include <vector>

#include "core/path.h"
#include "options/particle_options.h"
#include "particles/cover_particles.h"

namespace inkline {

struct CentrePhaseStats {
  size_t centres = 0;    // the pattern's centres on the periodic paths, held or new
  size_t carried = 0;    // centres of the frame before held on a path of this one (not beyond its ends)
  size_t inserted = 0;   // new centres put in gaps between carried ones
  size_t joined = 0;     // paths no centre reached that continue a pattern beyond their end
  size_t cut_paths = 0;  // paths cut where two patterns of the frame before meet
  size_t paths = 0;      // paths whose phase the centres set
};

/// Sets the phase of every periodic path (period_of at least 0.5 px, 2 points or more) that
/// passes within P/8 of a centre drawn the frame before (the points of `before`, last frame's
/// paths with their phases, where the phase is a whole number of periods), in a direction
/// within opt.similar_direction_deg of its own either way:
/// - Each such centre moves to the nearest point of every such path (of an open path beyond
///   its end, on the line its end segment reaches on; a centre no path runs along is held at
///   the end of the nearest, kEndMarginPx inside it).
/// - Of centres closer along a path than kMinSpacingShare × P (or than a whole on-part) the
///   nearer to it is kept, except where the two were drawn by different paths and lie more
///   than P/8 apart, one pattern giving way to the other: the path is then cut between them,
///   the pieces replacing it in place and in order (paths may grow in number).
/// - Between two kept centres kInsertSpacingShare × P apart or more, new ones are put evenly,
///   as many as make the spacing nearest P.
/// - An open path no centre reached continues the pattern of the nearest centre (of this
///   frame, or of the frame before) within kJoinShare × P beyond one of its ends.
/// The phase then runs at the pattern's own pace (slope 1) within half_of(mesh, kind) of each
/// centre (a dash's on-part stays its length) and beyond the first and last centres of an open
/// path, and evenly between: the gaps take up the spacing's change. Vertices are inserted where
/// the pace changes. Paths none of this reaches keep the phase they have (none, when they had
/// none). Non-stretching strokes only.
CentrePhaseStats centre_phase(std::vector<Path>& paths, const std::vector<Path>& before,
                              const PeriodOf& period_of, const PeriodOf& half_of,
                              const ParticleOptions& opt);

/// The centres of a path with a phase: the points where its phase is a whole number of
/// periods P, with the unit direction of the path there (in order along it; a closed path's
/// return to its first point is not counted twice).
struct PatternCentre {
  glm::dvec2 p{0.0};
  glm::dvec2 dir{0.0};
};
std::vector<PatternCentre> pattern_centres(const Path& path, double P);

}  // namespace inkline
