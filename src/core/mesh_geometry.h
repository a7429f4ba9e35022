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

  size_t n_faces() const { return faces.size(); }
  size_t n_edges() const { return edges.size(); }
};

}  // namespace inkline
