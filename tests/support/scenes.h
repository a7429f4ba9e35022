#pragma once
// Scenes built in code for the tests: meshes with analytic outlines, real sample meshes,
// and one call that renders a frame the way the CLI does.
#include <memory>
#include <string>
#include <vector>

#include "core/camera.h"
#include "scene/mesh.h"
#include "core/mesh_geometry.h"
#include "pipeline/render_frame.h"
#include "raster/scene_renderers.h"

namespace inkline::test {

/// Geometry of several meshes, each placed by (scale, offset) in world space.
struct Placed {
  Mesh mesh;
  double scale = 1.0;
  glm::dvec3 offset{0.0};
};
MeshGeometry geometry_of(const std::vector<Placed>& meshes);

/// A perspective camera looking at `target` from `eye`, z up, with near/far set from g.
Camera look_at(const MeshGeometry& g, glm::dvec3 eye, glm::dvec3 target = glm::dvec3(0.0),
               int width = 512, int height = 512, double fovy_deg = 35.0);

/// One frame as the CLI renders it, with renderers made for opt.
FrameResult render(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt = {});

/// A sample mesh from samples/meshes (fitted), or an empty optional-like null when the
/// file is absent (tests then GTEST_SKIP).
std::unique_ptr<MeshGeometry> sample_geometry(const std::string& name);

/// The foundation issue's camera: eye (2.5,-2.5,1.8), target 0, up z, fov 35, 512².
Camera foundation_camera(const MeshGeometry& g, int size = 512);

/// The bytes of a file ("" when it cannot be read).
std::string slurp(const std::string& path);

/// A fresh, empty folder under the test temp dir.
std::string fresh_dir(const std::string& name);

/// dir/prefix####.svg for frame k (the files of `-o prefix####.svg`).
std::string frame_file(const std::string& dir, const std::string& prefix, int k);

/// A UV sphere of radius 0.5 (96 × 48) written as dir/sphere.off; returns its path.
std::string write_sphere_off(const std::string& dir);

/// Points every `step` px along the segment a -> b (both ends included).
std::vector<glm::dvec2> sample_segment(glm::dvec2 a, glm::dvec2 b, double step);

}  // namespace inkline::test
