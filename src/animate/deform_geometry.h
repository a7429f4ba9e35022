#pragma once
// The scene's geometry with some meshes' vertices at new places: a mesh whose shape changes
// from frame to frame (<mesh procedural="wave">), its faces and edges the same.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh_geometry.h"

namespace inkline::animate {

/// New world-space positions for the vertices of one scene mesh.
struct MeshDeformation {
  uint32_t mesh = 0;          // which scene mesh (MeshGeometry::face_mesh, edge_mesh)
  uint32_t first_vertex = 0;  // its vertices: [first_vertex, first_vertex + positions.size())
  std::vector<glm::dvec3> positions;  // [world units]
};

/// g with each deformation's vertices moved to their positions, and what depends on them
/// made again exactly as append_geometry makes it: the unit normals of the mesh's faces
/// (cross product of the corners in their stored order, so the orientation is kept), the
/// normal cosines of its edges, the edge index's sharpness order, and the bounding box. The
/// faces, edges and the rest of the edge index stay as they are (the topology is the same),
/// so face and edge indices mean the same faces and edges from frame to frame. A face the
/// new positions make degenerate (zero area) keeps its former normal. Throws InternalError
/// when a deformation's vertices reach beyond g's.
void deform_geometry(MeshGeometry& g, const std::vector<MeshDeformation>& deformations);

}  // namespace inkline::animate
