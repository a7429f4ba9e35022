#include "pipeline/sequence.h"

#include <algorithm>
#include <cstdint>

#include <glm/glm.hpp>

#include "core/errors.h"
#include "core/limits.h"
#include "core/timer.h"
#include "core/tolerances.h"
#include "pipeline/scene_shape.h"
#include "scene/parse_text.h"
#include "stylize/style_frame.h"

namespace inkline {

bool is_sequence(const Scene& scene) {
  return scene.animation.has_frames || scene.has_render_frames || scene.animation.moves();
}

SequencePlan plan_sequence(const Scene& scene) {
  const Animation& a = scene.animation;
  SequencePlan plan;
  if (a.has_frames) plan.timeline = a.frames;
  else if (scene.has_render_frames) plan.timeline = scene.render_frames;
  else
    throw InputError(scene.source, "the scene moves but has no frames: give --frames A-B or "
                                   "<animation frames=\"A-B\">");
  plan.frames = scene.has_render_frames ? scene.render_frames : plan.timeline;
  if (plan.frames.first < plan.timeline.first || plan.frames.last > plan.timeline.last)
    throw InputError(scene.source, "option '--frames': frames " + std::to_string(plan.frames.first) + "-" +
                                       std::to_string(plan.frames.last) + " reach outside the animation's frames " +
                                       std::to_string(plan.timeline.first) + "-" + std::to_string(plan.timeline.last));
  plan.warmup_first = int(std::max<int64_t>(plan.timeline.first, int64_t(plan.frames.first) - scene.warmup_frames));
  return plan;
}

Sequence::Sequence(const Scene& scene, const PreparedScene& prepared, const FrameOptions& opt,
                   const SequencePlan& plan)
    : scene_(scene), prepared_(prepared), rest_(prepared.geometry), opt_(opt), plan_(plan) {
  spheres_ = spheres_over_time(prepared, scene.meshes.size());
  const animate::Sphere rest = animate::moved_bounds(spheres_, {});
  if (scene.camera_given) {
    camera_ = scene.camera;
    axis_ = {camera_.target, camera_.up};
  } else {
    // The shorthands turn about the scene's centre at rest; the camera holds every frame.
    axis_ = {rest.centre, {0.0, 0.0, 1.0}};
    camera_ = frame_sphere(scene.camera, rest.centre, rest.radius);
    std::vector<animate::Sphere> all;
    for (int k = plan_.timeline.first; k <= plan_.timeline.last; ++k)
      all.push_back(animate::moved_bounds(spheres_, pose(k).motion));
    const animate::Sphere bounds = animate::enclosing(all);
    camera_ = frame_sphere(scene.camera, bounds.centre, bounds.radius);
    camera_.near_plane = scene.camera.near_plane;
    camera_.far_plane = scene.camera.far_plane;
  }
  state_.sequence = true;
  if (opt_.style.enabled) {  // the distance cue's reference: the timeline's first frame
    const animate::FramePose first = pose(plan_.timeline.first);
    const MeshGeometry shaped = shape_at(prepared_, time_of(plan_.timeline.first));
    const MeshGeometry g = first.meshes_move ? animate::pose_geometry(shaped, first.motion) : shaped;
    state_.first_cues = style_frame(g, camera_of(first, plan_.timeline.first));
  }
}

animate::FramePose Sequence::pose(int frame) const {
  return animate::pose_at(scene_.animation, plan_.timeline, camera_, axis_, opt_.light_dir,
                          scene_.meshes.size(), frame);
}

Camera Sequence::camera_of(const animate::FramePose& p, int frame) const {
  const Camera& cam = p.camera;
  const std::string at = "frame " + std::to_string(frame) + ": ";
  if (!(cam.fovy_deg >= limits::kMinFovDeg && cam.fovy_deg < 180.0))
    throw InputError(scene_.source, at + "the camera's field of view " + format_number(cam.fovy_deg) +
                                        " leaves [" + format_number(limits::kMinFovDeg) + ", 180) degrees");
  const animate::Sphere s = animate::moved_bounds(spheres_, p.motion);
  const Camera out = with_depth_range(cam, s.centre, s.radius);
  if (const std::string problem = camera_problem(out); !problem.empty())
    throw InputError(scene_.source, at + "the camera: " + problem);
  return out;
}

Camera Sequence::camera_at(int frame) const { return camera_of(pose(frame), frame); }

double Sequence::time_of(int frame) const { return frame_time(plan_.timeline, scene_.animation.fps, frame); }

MeshGeometry Sequence::geometry_at(int frame) const {
  const animate::FramePose p = pose(frame);
  const MeshGeometry shaped = shape_at(prepared_, time_of(frame));
  return p.meshes_move ? animate::pose_geometry(shaped, p.motion) : shaped;
}

bool draws_ahead(const FrameOptions& opt) { return opt.detect.method != DetectMethod::Random; }

DrawnFrame Sequence::draw(int frame, SceneRenderers& renderers) {
  Timer t;
  DrawnFrame out;
  out.frame = frame;
  const animate::FramePose p = pose(frame);
  out.camera = camera_of(p, frame);
  // The frame's geometry: deforming meshes re-made at the frame's time, then every mesh
  // moved by its motion; the renderers draw it from now on (the same faces, new positions).
  const bool deforms = !prepared_.deforming.empty() && time_of(frame) != 0.0;  // t = 0: at rest
  if (deforms || p.meshes_move) {
    MeshGeometry shaped;
    if (deforms) shaped = shape_at(prepared_, time_of(frame));
    const MeshGeometry& base = deforms ? shaped : rest_;
    out.moved = std::make_unique<const MeshGeometry>(p.meshes_move ? animate::pose_geometry(base, p.motion)
                                                                   : std::move(shaped));
  }
  out.geometry = out.moved ? out.moved.get() : &rest_;
  const bool changed = out.moved != nullptr;
  if (changed || renderers_moved_) renderers.move_to(*out.geometry);
  renderers_moved_ = changed;
  out.options = opt_;
  out.options.light_dir = p.light_dir;
  out.pose_ms = t.ms();
  // What the images read of the state: that the frame is a sequence's, and where randomized
  // detection starts (never drawn ahead: draws_ahead).
  FrameState start;
  start.sequence = true;
  if (!draws_ahead(opt_)) start.silhouette_edges = state_.silhouette_edges;
  out.images = draw_frame_images(*out.geometry, out.camera, out.options, renderers, frame, start);
  out.draw_ms = t.ms();
  return out;
}

FrameResult Sequence::finish(DrawnFrame drawn) {
  FrameResult r = finish_frame(*drawn.geometry, drawn.camera, drawn.options, std::move(drawn.images), drawn.frame,
                               state_);
  state_ = r.state;  // frames are finished in order: each hands on to the next
  r.stats.ms.insert(r.stats.ms.begin(), {"pose", drawn.pose_ms});
  return r;
}

FrameResult Sequence::render(int frame, SceneRenderers& renderers) { return finish(draw(frame, renderers)); }

}  // namespace inkline
