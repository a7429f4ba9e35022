#pragma once
// Options of the linking stage (hybrid paper §5.2–5.3): overlap correction, CHECK-MATCH
// linking, and the optional Bézier smoothing of the linked polylines. Defaults are the
// paper's values.

namespace inkline {

/// How visible segments become paths.
enum class LinkMode {
  Hybrid,  // §5.2 overlap correction, then §5.3 image-space linking (CHECK-MATCH)
  Naive,   // the straw man (Bourdev §2.1): chain segments whose edges meet at a mesh vertex
  /// Bourdev §6.4: the ID image's silhouette particles linked into strokes (needs the ID
  /// image), each stroke's polyline from its particles' averaged ends.
  Particles,
};

struct LinkOptions {
  LinkMode mode = LinkMode::Hybrid;
  /// §5.2: two segments are "nearly parallel" when the angle between them is below this.
  double merge_angle_deg = 1.0;  // [degrees]
  /// §5.3 θmax: a pair is never linked when the angle between them is this or more.
  double max_angle_deg = 45.0;  // [degrees]
  /// §5.3 Dmax: the largest distance between the linked endpoints.
  double max_gap_px = 2.0;  // [output px]
  /// §5.3 n: side of the square searched in the ID image around each segment end.
  int search_px = 3;  // [ID-image px], odd
  /// Reach of the corrections: segments (before linking) and paths (after it) lying wholly
  /// within this distance of longer ones are eliminated as parasites (absorb_parasites), and
  /// §5.2's merges and eliminations only join segments within it of each other. 0 keeps
  /// every parasite and corrects as the paper does, however far apart.
  double absorb_px = 1.0;  // [output px]
  /// Rounds of the divorced segments' "second chance" (§5.3) before giving up.
  int second_chance_rounds = 4;  // [1]
  /// false: a path holds one kind of line (silhouette, border or crease), so that each kind
  /// can be drawn, weighted and layered on its own; true: a silhouette may run on into the
  /// crease or border it meets, as one stroke (the output before layers by kind).
  bool join_kinds = false;
  /// When > 0, each path is drawn as cubic Béziers that stay within this distance of its
  /// polyline; 0 draws the polyline itself.
  double smooth_px = 0.0;  // [output px]
};

/// "hybrid", "naive" or "particles".
const char* to_string(LinkMode m);

/// Parses "hybrid", "naive" or "particles"; returns false for anything else.
bool parse_link_mode(const char* text, LinkMode& out);

}  // namespace inkline
