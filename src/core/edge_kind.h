#pragma once
// Edge kinds as bit flags, carried on every edge, segment, path and stroke.
#include <cstdint>
#include <string>

namespace inkline {

enum class EdgeKind : uint8_t {
  None = 0,
  Silhouette = 1,  // joins a front-facing and a back-facing face
  Border = 2,      // has one face
  Crease = 4,      // joins two front faces whose normals differ by more than the crease angle
  All = 7,
};

constexpr EdgeKind operator|(EdgeKind a, EdgeKind b) {
  return static_cast<EdgeKind>(static_cast<uint8_t>(a) | static_cast<uint8_t>(b));
}
constexpr EdgeKind operator&(EdgeKind a, EdgeKind b) {
  return static_cast<EdgeKind>(static_cast<uint8_t>(a) & static_cast<uint8_t>(b));
}
constexpr bool any(EdgeKind k) { return k != EdgeKind::None; }

/// The one kind a line of kinds k is drawn, styled and layered as: the first of silhouette,
/// border, crease that it has (a path holds several only with --join-kinds or --linking
/// particles); None for none.
constexpr EdgeKind primary_kind(EdgeKind k) {
  for (EdgeKind one : {EdgeKind::Silhouette, EdgeKind::Border, EdgeKind::Crease})
    if (any(k & one)) return one;
  return EdgeKind::None;
}

/// "silhouette", "border", "crease", or a comma-joined list of them; "none" for no kind.
std::string to_string(EdgeKind k);

/// Parses a comma-separated list of kind names ("silhouette,border,crease", or "all").
/// Returns false on an unknown name.
bool parse_edge_kinds(const std::string& text, EdgeKind& out);

}  // namespace inkline
