#pragma once
// A scene rendered as a sequence of frames: its timeline, each frame posed (camera, light,
// meshes) and rendered with the state the frame before handed on (FrameState).
#include <vector>

#include "animate/pose.h"
#include "animate/pose_geometry.h"
#include "options/animation.h"
#include "options/frame_options.h"
#include "pipeline/frame_state.h"
#include "pipeline/prepare_scene.h"
#include "pipeline/render_frame.h"
#include "raster/scene_renderers.h"
#include "scene/scene.h"

namespace inkline {

/// The timeline a scene's animation runs over and the frames rendered.
struct SequencePlan {
  FrameRange timeline;  // <animation frames>, else --frames
  FrameRange frames;    // --frames, else the timeline
  /// The first frame rendered: frames.first, or up to --warmup frames before it within the
  /// timeline; those before frames.first are rendered unwritten, for the state they hand on.
  int warmup_first = 0;
};

/// Whether the scene is an animation (rendered frame by frame by Sequence) rather than a
/// still: it has <animation> frames, --frames, or anything that moves.
bool is_sequence(const Scene& scene);

/// The plan of a sequence. Throws InputError when something moves but no frames are given,
/// or --frames reaches outside the animation's frames.
SequencePlan plan_sequence(const Scene& scene);

class Sequence {
 public:
  /// The scene's animation over plan.timeline. Without a scene camera, the camera is framed
  /// by the sphere enclosing the meshes at every frame of the timeline, so that a turntable
  /// does not zoom (frame_sphere), and the shorthands turn about the scene's centre at rest
  /// along z. opt: what every frame draws with (its light is the animation's at each frame).
  Sequence(const Scene& scene, const PreparedScene& prepared, const FrameOptions& opt,
           const SequencePlan& plan);

  /// Frame k, posed and rendered: renderers (made from prepared.geometry for opt) are moved
  /// to the frame's geometry (geometry_at) when a mesh moves or deforms, near and far set for the frame (those the
  /// scene leaves at 0, from the moved meshes' spheres), and the frame rendered with the
  /// state the sequence hands on, which it then keeps for the next (frames are rendered in
  /// order). Adds ms.pose to the frame's stats. Throws InputError naming the frame when its
  /// camera is degenerate (the eye at the target, up along the view).
  FrameResult render(int frame, SceneRenderers& renderers);

  /// The camera at frame k, near and far set.
  Camera camera_at(int frame) const;
  /// The time of frame k: (k − the timeline's first frame) / fps [s]; deforming meshes
  /// (<mesh procedural="wave">) take their shape at it.
  double time_of(int frame) const;
  /// The geometry frame k is drawn from: deforming meshes at the frame's time (shape_at),
  /// then every mesh moved by its motion (animate::pose_geometry). render() draws this.
  MeshGeometry geometry_at(int frame) const;
  const SequencePlan& plan() const { return plan_; }
  /// What each frame is handed: the distance cue's reference, the cues of the timeline's
  /// first frame (frames may so be rendered in any order, or from the middle, alike), and
  /// the state the frame rendered last handed on (its silhouette edges, where randomized
  /// detection starts).
  const FrameState& state() const { return state_; }

 private:
  animate::FramePose pose(int frame) const;
  Camera camera_of(const animate::FramePose& pose, int frame) const;

  const Scene& scene_;
  const PreparedScene& prepared_;  // the meshes at rest, and which of them deform
  const MeshGeometry& rest_;
  FrameOptions opt_;
  SequencePlan plan_;
  Camera camera_;  // the scene's, or the automatic one; near/far as the scene gives them
  animate::TurnAxis axis_;
  std::vector<animate::Sphere> spheres_;  // per mesh, at rest (a deforming one: at every time)
  FrameState state_;
  bool renderers_moved_ = false;  // the renderers hold a moved pose, not the rest geometry
};

}  // namespace inkline
