#pragma once
// Silhouette particles (Bourdev §4): each 8-connected set of the ID image's pixels that
// belong to one feature edge, with the edge's visible span, its neighbours in the image and
// the phase of the periodic stroke drawn over it. Plain data, carried from frame to frame in
// ParticleState (pipeline/frame_state.h).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/edge_kind.h"
#include "core/path.h"

namespace inkline {

struct Particle {
  uint32_t edge = 0;  // index into MeshGeometry::edges
  uint32_t mesh = 0;  // scene mesh of the edge
  EdgeKind kind = EdgeKind::None;
  /// The edge's 2D direction (§4: counter-clockwise around the visible surface): as the
  /// boundary of its front face runs (a crease: as its face f0's boundary runs v0 -> v1).
  bool forward = true;  // the direction runs v0 -> v1
  double t0 = 0.0, t1 = 0.0;  // span covered, as t-values along the direction: t0 <= t1
  glm::dvec2 a{0.0}, b{0.0};  // beginning and end: the edge's projection at t0, t1 [output px]
  double za = 0.0, zb = 0.0;  // NDC depth at a and b
  glm::ivec2 begin_pixel{0}, end_pixel{0};  // its pixels nearest a and b [ID px]
  uint32_t pixels = 0;
  /// Arc length on screen from the edge's beginning (the visible part's, clipped to the
  /// near plane) to a [output px]: phase at the edge's beginning + this = phase at a.
  double origin_offset_px = 0.0;
  std::vector<uint32_t> adjacent;  // particles of the same frame whose pixels touch its own
  int32_t prev = -1, next = -1;    // neighbours in its stroke (§6.4), or -1
  /// Period of its style's pattern [output px]; 0: not periodic (no phase).
  double period = 0.0;
  /// The stroke phase at a [output px, in [0, period)], when defined.
  bool has_phase = false;
  double phase = 0.0;
  /// Where the phase came from before §6.5 recomputed it.
  enum class Source : uint8_t { None, Carried, Propagated } source = Source::None;
  double phase_before = 0.0;  // the carried or propagated phase (when source != None)
  /// PhaseCarry::Image: the phases at a of the paths drawn nearby the frame before (in its
  /// own direction; nearest first, one per path, at most kMaxCarried). phase is the first;
  /// the path this particle lies on picks the one its other particles agree with.
  std::vector<double> carried;
  static constexpr size_t kMaxCarried = 4;

  /// The edge's 2D direction on screen: unit, or (0, 0) for an edge seen end-on.
  glm::dvec2 dir{0.0};

  double length() const { return glm::length(b - a); }
  glm::dvec2 direction() const { return dir; }
};

/// The stroke phase stored on an edge (§6.2): the phase at the edge's beginning.
struct EdgePhase {
  uint32_t edge = 0;
  bool forward = true;  // the direction it was measured in
  double period = 0.0;  // [output px]
  double phase = 0.0;   // [output px, in [0, period)]
};

/// What one frame's particles hand to the next.
struct ParticleState {
  std::vector<Particle> particles;    // last frame's, with their final phases
  std::vector<EdgePhase> edge_phases; // sorted by edge
  std::vector<Path> paths;            // last frame's periodic paths, with their phases
};

}  // namespace inkline
