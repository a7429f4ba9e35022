#pragma once
// A scene: what to draw and how, as read from a scene file (docs/scene-format.md) or made
// from a bare mesh file, with the command line's settings laid over it (scene/settings.h).
// Plain data; the stages see only the FrameOptions it holds.
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "options/animation.h"
#include "options/frame_options.h"
#include "options/style.h"
#include "options/wave_options.h"

namespace inkline {

/// Style names chosen for lines (docs/styles.md): `all` for every kind, then per kind;
/// empty = inherit (a mesh's from <lines>, <lines>' = plain lines).
struct StyleChoice {
  std::string all, silhouette, border, crease;
  std::string hidden;  // the occluded parts of every kind (--hidden)
};

struct SceneMesh {
  std::string file;             // path as resolved (relative to the scene file's folder)
  /// A mesh made in code instead of read from a file: "wave" (a surface deformed over time:
  /// <mesh procedural="wave">, made at t = (frame − first frame) / fps). Empty: the file.
  std::string procedural;
  WaveOptions wave;             // procedural "wave": its size, grid and waves
  glm::dmat4 transform{1.0};    // applied after fit
  bool fit = false;             // centre the bounding box at the origin, largest side 1
  StyleChoice style;            // <mesh style silhouette-style …>
};

/// A mesh file as a bare-mesh scene takes it: fitted, no other transform.
inline SceneMesh fitted_mesh(std::string file) {
  SceneMesh m;
  m.file = std::move(file);
  m.fit = true;
  return m;
}

/// Where a scene's frames are written. Each pattern's extension (.svg, .pdf, .png) picks the
/// format; a run of '#' is the zero-padded frame number.
struct OutputOptions {
  std::string name;                          // <output name>: one file name.FORMAT per format
  std::vector<std::string> formats{"svg"};   // <output formats>, with name
  std::vector<std::string> files;            // <file pattern>…, in order
  /// A sequence into one .svg file without #### plays as an animation (--animate).
  bool animate = false;
  /// Frames whose files exist already are not rendered again (--resume).
  bool resume = false;
  /// A scene file's outputs may lie outside the current folder (--allow-outside).
  bool allow_outside = false;
  /// name.FORMAT for each format (when there is a name), then files.
  std::vector<std::string> patterns() const {
    std::vector<std::string> out;
    if (!name.empty())
      for (const std::string& f : formats) out.push_back(name + "." + f);
    out.insert(out.end(), files.begin(), files.end());
    return out;
  }
};

struct Scene {
  std::string source;                 // the scene file, or the mesh file for a bare mesh
  std::vector<SceneMesh> meshes;
  Camera camera;                      // its width/height are the output size [px]
  bool camera_given = false;          // false: frame the fitted meshes automatically
  /// --view, <camera view>: a standard orthographic view (front, back, left, right, top,
  /// bottom, iso), its axes from camera.up (resolve_page); empty: the camera as given.
  std::string view;
  /// --scale: the camera's ortho_height is the true scale's and framing only centres.
  bool true_scale = false;
  /// --sheet: the front, top, right and iso views on one page, laid out in first-angle
  /// (sheet_first_angle) or third-angle projection (docs/scene-format.md, "Standard views").
  bool sheet = false;
  bool sheet_first_angle = true;
  /// The stages' settings: <lines>, <link>, <hatch>, <light>, <output id-scale>, and the
  /// command line's. frame.style is made from the style choices below (resolve_styles).
  FrameOptions frame;
  /// --accuracy, <output accuracy>: when > 0, frame.visibility_mode and id_scale are chosen for
  /// the scene so that the drawn lines are within this of exact (choose_setting) [output px].
  double accuracy_px = 0.0;
  StyleChoice line_styles;            // <lines style silhouette-style …>: every mesh
  std::map<std::string, KindStyles> styles;  // <style name=…> definitions
  std::string style_preset;           // --style: this preset for every mesh and kind
  Animation animation;                // <animation>: how the scene moves over its timeline
  /// The frames rendered (--frames); none: the animation's timeline, or one still frame.
  bool has_render_frames = false;
  FrameRange render_frames;
  /// --warmup: the frames before render_frames.first (within the timeline) rendered unwritten
  /// first, for the state they hand on (a chunk of a longer animation, docs/distributed.md).
  int warmup_frames = 0;
  OutputOptions output;
};

}  // namespace inkline
