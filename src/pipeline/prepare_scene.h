#pragma once
// From a Scene to what every frame draws from: the world-space geometry of all its meshes
// and the camera (framing the meshes automatically when the scene gives none).
#include <string>
#include <vector>

#include "core/camera.h"
#include "core/mesh_geometry.h"
#include "options/wave_options.h"
#include "scene/scene.h"

namespace inkline {

/// A scene mesh whose shape changes with time (<mesh procedural="wave">): where its vertices
/// lie in PreparedScene::geometry and how to make them at a time (pipeline/scene_shape.h).
struct DeformingMesh {
  uint32_t mesh = 0;          // index into Scene::meshes
  uint32_t first_vertex = 0;  // its vertices in geometry, in the order wave_positions makes them
  glm::dmat4 to_world{1.0};   // fit (of the shape at t = 0), then the mesh's transform
  WaveOptions wave;
};

/// One view of a sheet (--sheet): its camera (a quarter of the image) and where its image
/// lies in the whole [output px].
struct SheetView {
  std::string view;
  Camera camera;
  glm::dvec2 offset_px{0.0};
};

struct PreparedScene {
  MeshGeometry geometry;          // every mesh at rest; a deforming one at t = 0
  std::vector<DeformingMesh> deforming;
  Camera camera;                  // near/far set from the scene bounds where left at 0
  size_t faces_in_files = 0;      // after triangulation, all meshes
  size_t degenerate_faces = 0;    // dropped entirely
  size_t non_manifold_faces = 0;  // kept as occluders, their edges not classified
  size_t bad_index_faces = 0;        // naming a vertex the file does not have: dropped
  size_t too_few_corners_faces = 0;  // 0, 1 or 2 corners: dropped
  size_t repeated_vertex_faces = 0;  // naming a vertex twice: dropped
  double load_ms = 0.0;
  /// What the user should hear of but is not an error (a true scale too large for the
  /// page), one sentence each, for stderr.
  std::vector<std::string> warnings;
  /// --sheet: the views, in the order drawn; camera is then the whole image's (unused).
  std::vector<SheetView> sheet;
};

/// Loads every mesh (load_mesh; a procedural one is made at t = 0), applies fit and
/// transform, and frames the camera. Throws InputError for bad meshes or a scene with no
/// faces left.
PreparedScene prepare_scene(const Scene& scene);

/// The automatic camera around a sphere: looks at its centre from the direction of the
/// default eye (2.5, -2.5, 1.8), z up, at base's fovy, from the distance at which the sphere
/// just fits the narrower field of view (orthographic: the view's height holds it). What a
/// sequence is framed by, so that it does not zoom as its meshes turn.
Camera frame_sphere(const Camera& base, glm::dvec3 centre, double radius);

/// frame_sphere around the bounding box's sphere.
Camera frame_bounds(const Camera& base, glm::dvec3 bbox_min, glm::dvec3 bbox_max);

/// The automatic camera of a still: from the direction of the default eye, z up, aimed and
/// placed so that the projected outline of g's vertices fills the image but for a margin of
/// kAutoFrameMargin of its width and height on each side (the narrower way fits; a model
/// whose outline is a point keeps frame_bounds' camera).
Camera frame_outline(const Camera& base, const MeshGeometry& g);

/// The margin frame_outline leaves on each side, as a fraction of the image's size.
constexpr double kAutoFrameMargin = 0.05;  // [1]

/// Near/far planes from the geometry's bounding sphere (those left at 0 in cam).
Camera with_scene_depth_range(const Camera& cam, const MeshGeometry& g);

}  // namespace inkline
