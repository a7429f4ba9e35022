#pragma once
#include <string>

#include "scene/mesh.h"
#include "scene/mesh_soup.h"

namespace inkline {

/// What loading dropped or found, reported in the stats (never silently lost).
struct MeshLoadReport {
  size_t faces_in_file = 0;          // faces after triangulation, as OpenMesh added them
  size_t degenerate_faces = 0;       // zero-area faces (collinear corners): dropped entirely
  size_t non_manifold_faces = 0;     // faces OpenMesh could not attach ("complex edge"):
                                     // kept as occluders, their edges are not classified (a
                                     // triangle of a polygon whose other triangles attached:
                                     // left out)
  size_t bad_index_faces = 0;        // faces naming a vertex the file does not have (an index
                                     // out of range or negative): dropped
  size_t too_few_corners_faces = 0;  // faces of 0, 1 or 2 corners: dropped
  size_t repeated_vertex_faces = 0;  // faces naming one vertex twice (STL: two corners at one
                                     // point; OBJ: only when, the repeats left out, fewer than
                                     // 3 corners remain): dropped
};

/// A loaded mesh and what loading dropped or found.
struct LoadedMesh {
  Mesh mesh;  // faces marked as non-manifold via status().fixed_nonmanifold()
  MeshLoadReport report;
};

/// Loads OFF, OBJ, PLY or STL (read_mesh_file: inkline's own readers) and builds the
/// OpenMesh mesh exactly as OpenMesh's reader did: the same vertices in the same order,
/// polygons fanned into triangles, a face OpenMesh cannot attach added again on copies of its
/// vertices and marked non-manifold. Throws InputError (naming the file, and the line of a
/// text file) for an unreadable, malformed, truncated or oversized file, non-finite or
/// oversized coordinates, and a mesh with no faces left.
LoadedMesh load_mesh(const std::string& path);

/// A loaded mesh as plain data and what loading dropped or found.
struct LoadedSoup {
  MeshSoup soup;
  MeshLoadReport report;
};

/// What load_mesh loads, as plain data: soup_of(load_mesh(path).mesh) and the same report,
/// without building OpenMesh's half-edges when they are not needed — when OpenMesh would
/// attach every triangle (pair_edges.h: every directed edge in one triangle, one fan at
/// every vertex), the edges are paired directly in linear time; otherwise the mesh is built
/// with OpenMesh as load_mesh builds it, and converted. The same errors as load_mesh.
LoadedSoup load_mesh_soup(const std::string& path);

/// The plain data of an OpenMesh mesh: its points, its faces' corners (as fv_range gives
/// them), their flags ("inkline:degenerate", status fixed_nonmanifold) and its edges.
MeshSoup soup_of(const Mesh& mesh);

}  // namespace inkline
