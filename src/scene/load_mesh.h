#pragma once
#include <string>

#include "scene/mesh.h"

namespace inkline {

/// What loading dropped or found, reported in the stats (never silently lost).
struct MeshLoadReport {
  size_t faces_in_file = 0;       // faces after triangulation, as OpenMesh added them
  size_t degenerate_faces = 0;    // zero-area faces (collinear corners): dropped entirely
  size_t non_manifold_faces = 0;  // faces OpenMesh could not attach ("complex edge"):
                                  // kept as occluders, their edges are not classified
};

struct LoadedMesh {
  Mesh mesh;  // faces marked as non-manifold via status().fixed_nonmanifold()
  MeshLoadReport report;
};

/// Loads OFF, OBJ, PLY or STL with OpenMesh IO; polygons are triangulated. Throws
/// InputError (naming the file) for an unreadable, empty or malformed file, or NaN or
/// infinite coordinates.
LoadedMesh load_mesh(const std::string& path);

}  // namespace inkline
