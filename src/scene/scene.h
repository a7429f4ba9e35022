#pragma once
// A scene: what to draw and how, as read from a scene file (docs/scene-format.md) or made
// from a bare mesh file plus command-line options.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "core/edge_kind.h"
#include "link/link_options.h"
#include "stylize/style.h"

namespace inkline {

/// Style names chosen for lines (docs/styles.md): `all` for every kind, then per kind;
/// empty = inherit (a mesh's from <lines>, <lines>' = plain lines).
struct StyleChoice {
  std::string all, silhouette, border, crease;
};

struct SceneMesh {
  std::string file;             // path as resolved (relative to the scene file's folder)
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

struct LineOptions {
  EdgeKind kinds = EdgeKind::All;  // which kinds are drawn
  double crease_angle_deg = 60.0;  // dihedral angle above which an edge is a crease
  StyleChoice style;               // <lines style silhouette-style …>: every mesh
};

struct OutputOptions {
  std::vector<std::string> patterns;  // e.g. "out/frame-####.svg"; format from extension
};

/// <hatch …>: pen-and-ink hatching (docs/scene-format.md); unset fields keep HatchOptions'
/// defaults, and the command line's --hatch* flags override these.
struct SceneHatch {
  bool enabled = false;                  // enabled="true"
  std::optional<double> density;         // [1], > 0 and ≤ 100
  std::optional<double> min_length_px;   // min-length [px], 0 … 1000
  std::optional<int> steps;              // 1 px steps each way, 1 … 10000
  std::optional<double> tolerance;       // [tone levels], > 0 and ≤ 255
  std::optional<double> wiggle_px;       // wiggle [px], 0 … 1000
};

struct Scene {
  std::string source;                 // the scene file, or the mesh file for a bare mesh
  std::vector<SceneMesh> meshes;
  Camera camera;                      // its width/height are the output size [px]
  bool camera_given = false;          // false: frame the fitted meshes automatically
  glm::dvec3 light_dir{-1.0, -2.0, 2.0};  // towards the infinite light (world): upper left of the default eye
  LineOptions lines;
  LinkOptions link;                   // <link>: overlap correction, linking, smoothing
  double id_scale = 1.0;              // ID-image resolution / output resolution
  OutputOptions output;
  std::map<std::string, KindStyles> styles;  // <style name=…> definitions
  SceneHatch hatch;                   // <hatch>
};

}  // namespace inkline
