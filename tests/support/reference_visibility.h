#pragma once
// An independent reference for the exact mode's drawn paths: each feature edge sampled
// densely in the image and every sample's visibility decided by a ray cast to the eye. It
// shares no code with src/visibility/ (only the camera and the mesh), so a test that matches
// inkline's drawn paths against it checks the exact visibility and the linking together.
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "core/feature_edge.h"
#include "core/mesh_geometry.h"

namespace inkline::test {

struct ReferenceLines {
  std::vector<std::vector<glm::dvec2>> lines;  // visible runs, each a straight piece [output px]
  size_t samples = 0;                          // rays cast
  size_t edges_skipped = 0;                    // edges with an end at or behind the eye's plane
};

/// The visible runs of each feature edge: samples every step_px along its image, each
/// visible when it lies inside the image and the ray from its 3D point towards the eye
/// (perspective) or against the view direction (orthographic) meets no face but the edge's
/// own two (Möller–Trumbore, barycentrics inclusive). A run ends halfway between its last
/// visible sample and the next hidden one, so its ends are within step_px / 2 of the truth.
ReferenceLines reference_visibility(const MeshGeometry& g, const Camera& cam,
                                    const std::vector<FeatureEdge>& features, double step_px = 0.02);

}  // namespace inkline::test
