#pragma once
// From loaded OpenMesh meshes to the plain world-space MeshGeometry the stages consume.
#include <glm/glm.hpp>

#include "scene/mesh.h"
#include "core/mesh_geometry.h"

namespace inkline {

/// docs/design.md "Fit": moves the bounding-box centre to the origin and scales uniformly so
/// that the largest bounding-box side is 1. A mesh whose box is a point is only moved.
glm::dmat4 fit_transform(const Mesh& mesh);

/// Appends a mesh, transformed by to_world, to g (its faces, normals and edges), tagging
/// them with mesh_index. Faces marked "inkline:degenerate" are left out; faces OpenMesh
/// marked non-manifold are kept as occluders but their edges are left out, as are edges
/// that touch a left-out face (never reported as borders). A transform with negative
/// determinant keeps the faces' outward orientation. Extends g.edge_index by the new edges.
void append_geometry(MeshGeometry& g, const Mesh& mesh, const glm::dmat4& to_world,
                     uint32_t mesh_index);

}  // namespace inkline
