#pragma once
// A scene: what to draw and how, as read from a scene file (docs/scene-format.md) or made
// from a bare mesh file plus command-line options.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/camera.h"
#include "core/edge_kind.h"

namespace inkline {

struct SceneMesh {
  std::string file;             // path as resolved (relative to the scene file's folder)
  glm::dmat4 transform{1.0};    // applied after fit
  bool fit = false;             // centre the bounding box at the origin, largest side 1
};

struct LineOptions {
  EdgeKind kinds = EdgeKind::All;  // which kinds are drawn
  double crease_angle_deg = 60.0;  // dihedral angle above which an edge is a crease
};

struct OutputOptions {
  std::vector<std::string> patterns;  // e.g. "out/frame-####.svg"; format from extension
};

struct Scene {
  std::string source;                 // the scene file, or the mesh file for a bare mesh
  std::vector<SceneMesh> meshes;
  Camera camera;                      // its width/height are the output size [px]
  bool camera_given = false;          // false: frame the fitted meshes automatically
  glm::dvec3 light_dir{-1.0, 1.0, 2.0};  // direction towards the infinite light (world)
  LineOptions lines;
  double id_scale = 1.0;              // ID-image resolution / output resolution
  OutputOptions output;
};

}  // namespace inkline
