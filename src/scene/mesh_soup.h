#pragma once
// A loaded mesh as plain data: its vertices, triangles and edges exactly as OpenMesh's
// topology has them (the same vertices, faces and edges in the same order), without the
// half-edge structure. What loading hands to append_geometry (build_geometry.h).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace inkline {

/// An edge as OpenMesh stores it: half-edge 0 runs v0 -> v1 and lies in face f0, half-edge
/// 1 runs v1 -> v0 and lies in face f1 (either kNoFace on a border).
struct SoupEdge {
  static constexpr uint32_t kNoFace = 0xffffffffu;
  uint32_t v0 = 0, v1 = 0;
  uint32_t f0 = kNoFace, f1 = kNoFace;
};

/// What a face is besides a triangle of the mesh (bits of MeshSoup::face_flags).
enum FaceFlag : uint8_t {
  kFaceDegenerate = 1,   // zero area (collinear corners): left out of the geometry
  kFaceNonManifold = 2,  // attached on copies of its vertices: an occluder, its edges unused
};

/// Vertices in the file's units, triangles (corners in OpenMesh's order), each face's
/// FaceFlag bits and the edges in OpenMesh's order.
struct MeshSoup {
  std::vector<glm::dvec3> positions;
  std::vector<glm::uvec3> faces;
  std::vector<uint8_t> face_flags;  // one per face
  std::vector<SoupEdge> edges;

  size_t n_faces() const { return faces.size(); }
};

}  // namespace inkline
