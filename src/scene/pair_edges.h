#pragma once
// The topology of a triangle soup without OpenMesh, when OpenMesh would build it without
// help: load_mesh_soup's fast path (load_mesh.h). Linear in the triangles (each vertex's
// half-edges sorted: times log of the largest degree, at most limits::kMaxFacesPerVertex).
#include <cstddef>
#include <vector>

#include "scene/mesh_soup.h"
#include "scene/read_mesh_file.h"

namespace inkline {

/// The triangles of f's polygons, fanned as OpenMesh's TriMesh::add_face fans them (corner 0
/// with each pair of neighbours: 0 1 2, 0 2 3, ...).
std::vector<glm::uvec3> fan_triangles(const MeshFile& f);

/// When adding `triangles` (over n_vertices vertices, each with 3 distinct valid corners)
/// one after another to an OpenMesh mesh would succeed for every one of them — every
/// directed edge in one triangle only, and the triangles around every vertex one fan (a
/// disk or a half-disk) — sets edges to the mesh's edges in OpenMesh's order (an edge is
/// made by the first triangle that has it, half-edge 0 running as in that triangle) and
/// returns true. Otherwise returns false and leaves edges empty (OpenMesh must decide which
/// faces are non-manifold).
bool pair_edges(size_t n_vertices, const std::vector<glm::uvec3>& triangles,
                std::vector<SoupEdge>& edges);

}  // namespace inkline
