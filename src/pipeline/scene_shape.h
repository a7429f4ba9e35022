#pragma once
// The scene's shape at a time: its deforming meshes (<mesh procedural="wave">) re-made at t
// seconds, every other mesh as it rests. What a sequence poses each frame from
// (pipeline/sequence.h), before the meshes' motion moves them (animate::pose_geometry).
#include <cstddef>
#include <vector>

#include "animate/pose_geometry.h"
#include "core/mesh_geometry.h"
#include "options/animation.h"
#include "pipeline/prepare_scene.h"

namespace inkline {

/// The time of frame k of a timeline: (k − timeline.first) / fps [s], so that the
/// timeline's first frame is at 0, as a still is.
double frame_time(const FrameRange& timeline, double fps, int frame);

/// prepared.geometry with the vertices of every deforming mesh made at time t [s]
/// (wave_positions, then its to_world) and what depends on them made again
/// (animate::deform_geometry: face normals, normal cosines, the sharpness order, the bounding
/// box). Faces and edges keep their indices: face f is the same triangle of the same grid
/// cell at every t. At t = 0 it is prepared.geometry exactly; without deforming meshes, it is
/// prepared.geometry at every t.
MeshGeometry shape_at(const PreparedScene& prepared, double t_s);

/// Per scene mesh, a sphere that holds it at every time: animate::mesh_spheres of the
/// geometry at rest, and for a deforming mesh the sphere around the world box of the box its
/// waves never leave (the square, ± wave_height_bound in z) through that box's corners.
std::vector<animate::Sphere> spheres_over_time(const PreparedScene& prepared, size_t mesh_count);

}  // namespace inkline
