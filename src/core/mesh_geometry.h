#pragma once
// Plain world-space geometry of all meshes of a frame: what the stages consume.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace inkline {

/// An edge of the mesh with the faces on each side. f0 is the face whose boundary runs
/// v0 -> v1; f1 is the other face, or kNoFace for a border edge.
struct MeshEdge {
  static constexpr uint32_t kNoFace = 0xffffffffu;
  uint32_t v0 = 0, v1 = 0;
  uint32_t f0 = kNoFace, f1 = kNoFace;
  /// cos of the angle between the two face normals (1 for a border edge): view-independent,
  /// so computed once at load.
  double normal_cos = 1.0;
};

/// The view-independent index of a MeshGeometry's edges, for searches that test some edges
/// only (randomized silhouette detection, src/silhouette/): the edges around each vertex, as
/// compressed rows, and the edges ordered by sharpness. Made once where the geometry is
/// built (append_geometry extends it mesh by mesh); 12 bytes an edge and 4 a vertex.
struct EdgeIndex {
  /// The edges touching vertex v: vertex_edges[vertex_edge_offsets[v] .. [v + 1]), by index.
  std::vector<uint32_t> vertex_edge_offsets;  // n_vertices + 1 entries
  std::vector<uint32_t> vertex_edges;         // 2 per edge
  /// Every edge, the border edges first, then the others by normal_cos ascending (ties by
  /// index): the edges that may be creases for a crease angle are a prefix (sharpness_key).
  std::vector<uint32_t> by_sharpness;
};

/// Triangles, their unit normals and the edges between them, in world space.
/// faces may include occluder-only faces (non-manifold pieces) that no edge refers to.
struct MeshGeometry {
  std::vector<glm::dvec3> positions;
  std::vector<glm::uvec3> faces;
  std::vector<glm::dvec3> face_normals;  // unit length (faces are never degenerate here)
  std::vector<uint32_t> face_mesh;       // which scene mesh a face came from
  std::vector<MeshEdge> edges;
  std::vector<uint32_t> edge_mesh;       // which scene mesh an edge came from
  glm::dvec3 bbox_min{0.0}, bbox_max{0.0};
  EdgeIndex edge_index;                  // kept by posing (the topology stays)

  size_t n_faces() const { return faces.size(); }
  size_t n_edges() const { return edges.size(); }
};

/// The key by_sharpness is sorted by: -2 for a border edge (before every other), else
/// normal_cos (a NaN counts as flat, 1). An edge can be a crease only when its key is below
/// cos(crease angle), and a border only when its key is -2.
inline double sharpness_key(const MeshEdge& e) {
  if (e.f1 == MeshEdge::kNoFace) return -2.0;
  return e.normal_cos == e.normal_cos ? e.normal_cos : 1.0;
}

/// Whether g.edge_index is complete for g's vertices and edges.
bool has_edge_index(const MeshGeometry& g);

/// The edge index of g, made from scratch.
EdgeIndex make_edge_index(const MeshGeometry& g);

/// Extends g.edge_index, complete for the vertices before first_vertex and the edges before
/// first_edge, by the vertices and edges appended since, which touch only each other (a
/// mesh appended whole): linear in the new edges plus the old ones' by_sharpness. Remakes
/// the index whole when it was not complete.
void extend_edge_index(MeshGeometry& g, size_t first_vertex, size_t first_edge);

/// Sorts g.edge_index.by_sharpness again, after normal_cos changed (a pose that does not
/// keep angles, a deforming mesh): the order make_edge_index gives. Leaves an index that does
/// not list every edge as it is. Linear in the edges (a radix sort).
void sort_by_sharpness(MeshGeometry& g);

}  // namespace inkline
