#pragma once
// Options of the silhouette particles (Bourdev, "Rendering Nonphotorealistic Strokes with
// Temporal and Arc-Length Coherence", src/particles/): the phase of periodic strokes carried
// from frame to frame. The paper gives no numbers for its thresholds; these are inkline's,
// measured in docs/accuracy.md ("Coherence").

#include <cstdint>

namespace inkline {

/// Where a particle's phase comes from in the frame after (§6.2).
enum class PhaseCarry : uint8_t {
  /// The paper's: the phase stays on the edge (at its beginning) while it is drawn, and only
  /// an edge no longer drawn passes it to a successor found along its perpendicular. The
  /// pattern then sticks to the surface, and slides along an outline the surface moves along
  /// (a turntable's top and bottom outlines): docs/accuracy.md, "Coherence".
  Edge,
  /// inkline's: every particle takes the phase drawn nearest its beginning the frame before
  /// (the nearest point of each former path of the same mesh within search_px, similar
  /// direction either way): the pattern holds still on screen where the outline does.
  Image,
  /// inkline's default, on top of Image: the pattern's centres (a dash's middle) drawn the
  /// frame before are held where they were, each on the nearest line within P/8, new ones put
  /// only where the gaps grow wide, and a line no centre reaches continues the pattern of the
  /// nearest centre beyond its end (particles/centre_phase.h). The dashes keep their length
  /// and their place; the gaps between them vary (from 0.75 to 1.5 periods). Image's phase
  /// draws a line no centre is near. Non-stretching strokes with settle 0 only; otherwise
  /// as Image.
  Centres,
};

struct ParticleOptions {
  /// Periodic strokes keep their phase from frame to frame in a sequence (a still has no
  /// frame before). Off: every frame starts each stroke's pattern anew (seeded from its first
  /// point), as before particles.
  bool coherence = true;
  PhaseCarry carry = PhaseCarry::Centres;
  /// §4: a non-stretching stroke keeps its period on screen (arc-length coherence, §6.5.1;
  /// with Centres, its dashes keep their length and the gaps vary); a stretching one lets
  /// the period vary to keep the phase of its particles (§6.5.2).
  bool stretching = false;
  /// §6.5.2 weight of arc-length against temporal coherence in a stretching stroke: how fast
  /// its period returns to the style's.
  double elasticity = 0.5;  // [1], in [0, 1)
  /// §6.2: how far the phase of the frame before is looked for: the former paths near a
  /// particle (Image), or the successor of a particle whose edge is no longer drawn, along
  /// the perpendicular from its middle to either side (Edge).
  double search_px = 3.0;  // [output px]
  /// §6.2 "similar direction" of a phase recipient and §6.4 condition 6: directions at most
  /// this far apart.
  double similar_direction_deg = 45.0;  // [degrees]
  /// §6.4 second pass: weights of conditions 4 (neighbours last frame), 5 (edges share a
  /// vertex), 6 (similar directions), 7 (beginning pixel next to end pixel), and the
  /// threshold their sum must reach. With these, two adjacent edges at a sharp angle (5 + 7)
  /// are not linked, while a silhouette continuing on another edge (6 + 7, the paper's
  /// semi-occluded edges of Fig. 2) is.
  double weight_previous = 2.0, weight_adjacent_edges = 1.5, weight_direction = 2.0,
         weight_pixels = 1.5;  // [1]
  double link_threshold = 3.5;  // [1]
  /// Each frame, a path's carried phase moves this share of the way (on the circle of the
  /// period) toward the phase a path without a frame before gets: its pattern started at the
  /// path's beginning. Not in the paper: it makes the carried phases forget where a run
  /// started, so that a chunk of an animation started later (--warmup, docs/distributed.md)
  /// comes to agree with an uninterrupted run: by the arithmetic alone after about
  /// ln(8) / settle frames, measured 12–48 frames at 0.3 (48 at 0.2). 0: the phases never forget
  /// (the paper's). Above 0, Centres carries as Image does (held centres never forget).
  double settle = 0.0;  // [1 / frame], in [0, 1]
  /// §7.2 "parasite" strokes: particles shorter than this are not drawn. 0 draws all.
  double min_particle_px = 0.0;  // [output px]
};

}  // namespace inkline
