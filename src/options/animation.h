#pragma once
// An animation: a timeline of frames and how the camera, each mesh and the light move over
// it, as keyframes and as the shorthands turntable, orbit, zoom and light turn
// (docs/scene-format.md, "<animation>"). Plain data; src/animate/ evaluates it at a frame.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace inkline {

/// Frames first … last, inclusive.
struct FrameRange {
  int first = 1, last = 1;
  int count() const { return last - first + 1; }
  bool contains(int frame) const { return frame >= first && frame <= last; }
};

/// How a channel moves between its keys.
enum class Interpolation : uint8_t {
  Linear,  // straight between keys; rotations and directions by slerp (constant angular speed)
  Smooth,  // through the keys with continuous velocity: cubic Hermite with Catmull–Rom
           // tangents; rotations and directions by Shoemake's squad
};

/// The value of a channel at a frame.
template <class T>
struct Key {
  int frame = 1;
  T value{};
};

/// A right-handed rotation by deg degrees about axis (not zero).
struct Rotation {
  glm::dvec3 axis{0.0, 0.0, 1.0};
  double deg = 0.0;
};

/// The motion of one scene mesh, applied after its own transform: scale, then rotate, then
/// translate, in world space. A channel without keys stays at rest (identity).
struct MeshKeys {
  uint32_t mesh = 0;  // index into Scene::meshes
  std::vector<Key<glm::dvec3>> translate;  // [world units]
  std::vector<Key<Rotation>> rotate;
  std::vector<Key<glm::dvec3>> scale;      // factors, not zero
};

struct Animation {
  /// The timeline the shorthands and keys run over; none: the frames rendered (--frames),
  /// or a still.
  bool has_frames = false;
  FrameRange frames;
  /// Playback rate of an animated SVG, the --stats figures, and the clock of deforming
  /// meshes (<mesh procedural="wave">): frame k is at (k − frames.first) / fps seconds.
  double fps = 24.0;  // [frames/s]
  Interpolation interpolation = Interpolation::Smooth;

  /// Camera channels; a channel without keys keeps the scene camera's value.
  std::vector<Key<glm::dvec3>> eye, target, up;  // [world units]
  std::vector<Key<double>> fov;                   // [degrees]
  /// Direction towards the light; without keys, the scene's.
  std::vector<Key<glm::dvec3>> light;
  std::vector<MeshKeys> meshes;

  /// Shorthands over the timeline first … last (N frames), after the keys. Frame k:
  /// turntable: every mesh turns by turntable_deg · (k − first) / N about the axis through
  /// the camera's target along its up; orbit: the eye and up turn about that axis by
  /// −orbit_deg · (k − first) / N; zoom: the eye's distance to the target is scaled from 1 at
  /// first to 1 / zoom at last, linearly; light turn: the light turns about the up axis by
  /// light_turn_deg · (k − first) / N. 360 over N frames loops without a repeated frame.
  double turntable_deg = 0.0;   // [degrees]
  double orbit_deg = 0.0;       // [degrees]
  double zoom = 1.0;            // [1]
  double light_turn_deg = 0.0;  // [degrees]

  /// Whether anything moves (a still when not).
  bool moves() const {
    return !eye.empty() || !target.empty() || !up.empty() || !fov.empty() || !light.empty() ||
           !meshes.empty() || turntable_deg != 0.0 || orbit_deg != 0.0 || zoom != 1.0 ||
           light_turn_deg != 0.0;
  }
};

}  // namespace inkline
