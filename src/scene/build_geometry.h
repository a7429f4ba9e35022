#pragma once
// From loaded meshes (plain MeshSoup, or OpenMesh meshes) to the plain world-space
// MeshGeometry the stages consume.
#include <glm/glm.hpp>

#include "core/mesh_geometry.h"
#include "scene/mesh.h"
#include "scene/mesh_soup.h"

namespace inkline {

/// docs/design.md "Fit": moves the bounding-box centre to the origin and scales uniformly so
/// that the largest bounding-box side is 1. A mesh whose box is a point is only moved.
glm::dmat4 fit_transform(const MeshSoup& mesh);
glm::dmat4 fit_transform(const Mesh& mesh);

/// Appends a mesh, transformed by to_world, to g (its faces, normals and edges), tagging
/// them with mesh_index. Degenerate faces are left out; non-manifold faces are kept as
/// occluders but their edges are left out, as are edges that touch a left-out face (never
/// reported as borders). A transform with negative determinant keeps the faces' outward
/// orientation. Extends g.edge_index by the new edges.
void append_geometry(MeshGeometry& g, const MeshSoup& mesh, const glm::dmat4& to_world,
                     uint32_t mesh_index);
/// The same, handing the mesh over: its memory is given back before the edge index is made
/// (a mesh of 4 M faces: about 200 MB less at the peak of loading). mesh is left empty.
/// index_edges false leaves g.edge_index alone (incomplete: has_edge_index is then false),
/// for geometry that no randomized detection will search (docs/performance.md, "Loading").
void append_geometry(MeshGeometry& g, MeshSoup&& mesh, const glm::dmat4& to_world,
                     uint32_t mesh_index, bool index_edges = true);
/// The same for an OpenMesh mesh: faces marked "inkline:degenerate" are the degenerate ones,
/// faces OpenMesh marked non-manifold the non-manifold ones (soup_of, load_mesh.h).
void append_geometry(MeshGeometry& g, const Mesh& mesh, const glm::dmat4& to_world,
                     uint32_t mesh_index);

}  // namespace inkline
