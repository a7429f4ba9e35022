#pragma once
// A scene rendered as a sequence of frames: its timeline, each frame posed (camera, light,
// meshes) and rendered with the state the frame before handed on (FrameState).
#include <memory>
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

/// A frame of a sequence posed and its images drawn (Sequence::draw): what Sequence::finish
/// completes. It owns what it needs, so that it may be finished on another thread while the
/// sequence draws the next frame.
struct DrawnFrame {
  int frame = 0;
  Camera camera;         // near and far set
  FrameOptions options;  // the sequence's, lit as the frame is
  std::unique_ptr<const MeshGeometry> moved;  // the frame's geometry when a mesh moves or deforms
  const MeshGeometry* geometry = nullptr;     // moved, or the meshes at rest
  FrameImages images;
  double pose_ms = 0.0;  // posing the geometry and the camera
  double draw_ms = 0.0;  // all of draw, the pose included
};

/// Whether frame k+1 of a sequence drawn with opt may be drawn (Sequence::draw) before frame k
/// is finished: unless randomized detection starts each frame from the silhouette the frame
/// before found.
bool draws_ahead(const FrameOptions& opt);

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

  /// render() in two parts. draw: frame k posed, the renderers moved to it and its images
  /// drawn (draw_frame_images); it reads none of the state the frames hand on (but randomized
  /// detection's start, see draws_ahead), so frame k+1 may be drawn while frame k is finished
  /// on another thread. Only one thread may draw (the renderers' OpenGL context is one).
  DrawnFrame draw(int frame, SceneRenderers& renderers);
  /// finish: the frame's FrameResult from its images and the state the frame finished before
  /// handed on (frames are finished in order; finish_frame), which it then keeps for the next.
  /// It uses no renderer.
  FrameResult finish(DrawnFrame drawn);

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
