#pragma once
// The scene's geometry moved to a frame's pose: each mesh by its motion.
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh_geometry.h"

namespace inkline::animate {

/// A sphere enclosing some geometry [world units].
struct Sphere {
  glm::dvec3 centre{0.0};
  double radius = 0.0;
};

/// Per scene mesh (MeshGeometry::face_mesh), the sphere around the centre of its bounding
/// box through the box's corners. A mesh with no faces gets radius 0 at the origin.
std::vector<Sphere> mesh_spheres(const MeshGeometry& g, size_t mesh_count);

/// The spheres moved by each mesh's motion (the radius scaled by the motion's largest
/// stretch), and the sphere enclosing them all.
Sphere moved_bounds(const std::vector<Sphere>& spheres, const std::vector<glm::dmat4>& motion);

/// A sphere enclosing all the spheres: around the centre of their bounding box (not the
/// smallest one, but never far from it and cheap).
Sphere enclosing(const std::vector<Sphere>& spheres);

/// rest (each mesh fitted and placed by its own transform) with every mesh moved by its
/// motion: positions, unit face normals, the edges' normal cosines and the bounding box. A
/// mesh whose motion is the identity keeps its data exactly; under a rotation with uniform
/// scale the normal cosines are kept (they do not change), under any other motion they are
/// recomputed (and the edge index's sharpness order sorted again; the rest of the edge index
/// is kept, the topology being the same). motion: one per scene mesh; each keeps
/// orientation (determinant > 0).
MeshGeometry pose_geometry(const MeshGeometry& rest, const std::vector<glm::dmat4>& motion);

}  // namespace inkline::animate
