#pragma once
// The per-vertex operations of an artistic stroke (hybrid paper §6), as small pure
// functions on image-space polylines [output px]. stylize_paths() chains them.
#include <vector>

#include <glm/glm.hpp>

#include "core/math.h"  // arc_lengths
#include "options/style.h"

namespace inkline {

/// A polyline with a value per point (NDC depth), as stylizing carries it.
struct StrokeLine {
  std::vector<glm::dvec2> points;  // [output px]
  std::vector<double> depth;       // NDC depth per point
};

/// Drops consecutive points closer than tol::kSamePointPx (zero-length segments: the
/// first point's depth is kept). A closed line's repeated last point is dropped too.
StrokeLine drop_repeated_points(const StrokeLine& in, bool closed);

/// §6.2.1 resampling: each segment longer than max_spacing_px is divided linearly into
/// ceil(length / max_spacing_px) equal parts (depth interpolated); the shape is unchanged.
/// max_spacing_px <= 0 leaves the line as it is.
StrokeLine resample(const StrokeLine& in, double max_spacing_px);

/// §6.1 rib scale f = |r| / |r . n| at a vertex whose incoming and outgoing unit directions
/// are d_in and d_out (n = the outgoing segment's normal, r along the bisector of the two
/// normals), capped at miter_limit: 1 on a straight line, sqrt(2) at 90 degrees, the cap at
/// (and near) a 180-degree turn.
double miter_scale(glm::dvec2 d_in, glm::dvec2 d_out, double miter_limit);

/// Unit rib direction at a vertex: the bisector of the normals of the incoming and outgoing
/// segments (normal of d = (-d.y, d.x)). At an exact 180-degree turn the normals cancel and
/// the rib is defined as d_in (it points on past the turn, scaled by the cap).
glm::dvec2 rib_direction(glm::dvec2 d_in, glm::dvec2 d_out);

/// §6.1 ribs: rib i = rib_direction * half_width[i] * miter_scale. An end vertex of an open
/// line takes its one segment's normal (scale 1): a two-vertex line gives a rectangle. A
/// closed line (first point not repeated) wraps around. points must have no repeated
/// consecutive points (drop_repeated_points) and at least 2 of them; half_width the same size.
std::vector<glm::dvec2> ribs(const std::vector<glm::dvec2>& points,
                             const std::vector<double>& half_width, bool closed,
                             double miter_limit);

/// Unit bisector normals (ribs of half width 1 without the miter scale), as the wiggle
/// moves vertices along them.
std::vector<glm::dvec2> vertex_normals(const std::vector<glm::dvec2>& points, bool closed);

/// §6.2.1 flare factor at vertex i of n: Forward sqrt(1 - t^2), t = i / (n - 1) (1 at the
/// first vertex, 0 at the last); Symmetric with t = 2 i / (n - 1) - 1 (0 at both ends, 1 in
/// the middle); None 1. n = 1 gives 1.
double flare_factor(FlareMode mode, size_t i, size_t n);

/// Inside taper (§6.2.2) at distance s from the nearer end over length L:
/// sqrt(1 - (1 - s/L)^2) for s < L (0 at the end), else 1. L <= 0 gives 1.
double taper_inside_factor(double s, double length);

/// Extension taper (§6.2.2) at distance s beyond an end over length L: sqrt(1 - (s/L)^2)
/// (1 at the end, 0 at s = L: a rounded cap when L is the half width).
double taper_extend_factor(double s, double length);

/// §6.2.3 depth cue: max(0, 1 + S (z_max + z_min - 2 z) / (z_max - z_min)): 1 + S at the
/// front (z = z_min), 1 - S at the back. A flat range (z_max - z_min below
/// tol::kFlatDepthRangeNdc) gives 1.
double depth_cue_factor(double S, double z, double z_min, double z_max);

/// §6.2.3 distance cue sqrt(D_c / D_i), with D in screen px per world unit at the mesh
/// origin (the paper's ratio is object/screen; its own text, "as the object approaches the
/// camera, the silhouettes widen", needs screen/object). Non-positive inputs give 1.
double distance_cue_factor(double px_per_unit_now, double px_per_unit_initial);

}  // namespace inkline
