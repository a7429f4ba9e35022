#pragma once
// Where everything is at one frame of an animation: the camera, the light and each mesh's
// motion, from the keys and then the shorthands (options/animation.h).
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "options/animation.h"

namespace inkline::animate {

/// The axis the shorthands turn about: through point along dir (the scene camera's target
/// and up; for an automatic camera, the centre of the scene at rest and z).
struct TurnAxis {
  glm::dvec3 point{0.0};
  glm::dvec3 dir{0.0, 0.0, 1.0};
};

struct FramePose {
  Camera camera;        // eye, target, up, fov at this frame; near/far as the scene's (0: automatic)
  glm::dvec3 light_dir;  // towards the light, world
  /// Per scene mesh: its motion at this frame, applied after its own transform (world).
  std::vector<glm::dmat4> motion;
  bool meshes_move = false;  // some motion is not the identity
};

/// The pose at `frame` of the timeline: the camera channels of the keys over `camera` (the
/// scene's), the light's over `light_dir`, each mesh's motion from its keys; then turntable
/// (meshes), orbit and zoom (camera) and light turn about `axis`. A turntable of a scene
/// without mesh keys is posed as what it looks like: the camera and the light turned the
/// other way about the axis, no mesh moved (the same picture, and --orbit D then draws
/// exactly --turntable D's lines). mesh_count: how many meshes the scene has.
FramePose pose_at(const Animation& a, const FrameRange& timeline, const Camera& camera,
                  const TurnAxis& axis, glm::dvec3 light_dir, size_t mesh_count, int frame);

/// A right-handed rotation by deg about the axis through point along dir, as a matrix.
glm::dmat4 rotation_about(glm::dvec3 point, glm::dvec3 dir, double deg);

}  // namespace inkline::animate
