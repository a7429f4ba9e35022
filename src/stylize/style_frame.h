#pragma once
// What the depth and distance cues (hybrid paper §6.2.3) need to know of each mesh in a
// frame: its NDC depth range and its scale on screen at its origin.
#include <vector>

#include "core/camera.h"
#include "core/mesh_geometry.h"

namespace inkline {

/// Per mesh, per frame.
struct MeshCue {
  double z_min = 0.0, z_max = 0.0;   // NDC depth bounds of the mesh's vertices
  /// D: screen length per object-space length at the mesh origin [output px / world unit]
  /// (the origin is the centre of the mesh's bounding box in world space).
  double px_per_unit = 0.0;
};

/// Per-frame input of stylize_paths(), indexed by Path::mesh; a mesh missing here gets no cue.
struct StyleFrame {
  std::vector<MeshCue> meshes;
};

/// The cues of every mesh of g seen by cam (near/far set).
StyleFrame style_frame(const MeshGeometry& g, const Camera& cam);

}  // namespace inkline
