#include "support/scenes.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "pipeline/prepare_scene.h"
#include "scene/build_geometry.h"
#include "scene/load_mesh.h"
#include "scene/procedural_mesh.h"

namespace fs = std::filesystem;

namespace inkline::test {

MeshGeometry geometry_of(const std::vector<Placed>& meshes) {
  MeshGeometry g;
  for (size_t i = 0; i < meshes.size(); ++i) {
    glm::dmat4 m(1.0);
    m[0][0] = m[1][1] = m[2][2] = meshes[i].scale;
    m[3] = glm::dvec4(meshes[i].offset, 1.0);
    append_geometry(g, meshes[i].mesh, m, uint32_t(i));
  }
  return g;
}

Camera look_at(const MeshGeometry& g, glm::dvec3 eye, glm::dvec3 target, int width, int height,
               double fovy_deg) {
  Camera cam;
  cam.eye = eye;
  cam.target = target;
  cam.up = {0.0, 0.0, 1.0};
  cam.fovy_deg = fovy_deg;
  cam.width = width;
  cam.height = height;
  return with_scene_depth_range(cam, g);
}

FrameResult render(const MeshGeometry& g, const Camera& cam, const FrameOptions& opt) {
  SceneRenderers renderers(g, opt);
  return render_frame(g, cam, opt, renderers);
}

std::unique_ptr<MeshGeometry> sample_geometry(const std::string& name) {
  const std::string file = std::string(INKLINE_SOURCE_DIR) + "/samples/meshes/" + name + ".off";
  if (!fs::exists(file)) return nullptr;
  LoadedMesh loaded = load_mesh(file);
  auto g = std::make_unique<MeshGeometry>();
  append_geometry(*g, loaded.mesh, fit_transform(loaded.mesh), 0);
  return g;
}

Camera foundation_camera(const MeshGeometry& g, int size) {
  return look_at(g, {2.5, -2.5, 1.8}, glm::dvec3(0.0), size, size, 35.0);
}

std::string frame_file(const std::string& dir, const std::string& prefix, int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%04d", k);
  return dir + "/" + prefix + buf + ".svg";
}

std::string write_sphere_off(const std::string& dir) {
  const std::string path = dir + "/sphere.off";
  const Mesh m = make_uv_sphere(0.5, 96, 48);
  std::ofstream f(path);
  f << "OFF\n" << m.n_vertices() << ' ' << m.n_faces() << " 0\n";
  for (auto v : m.vertices()) f << m.point(v)[0] << ' ' << m.point(v)[1] << ' ' << m.point(v)[2] << '\n';
  for (auto fh : m.faces()) {
    f << "3";
    for (auto v : m.fv_range(fh)) f << ' ' << v.idx();
    f << '\n';
  }
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("inkline-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::vector<glm::dvec2> sample_segment(glm::dvec2 a, glm::dvec2 b, double step) {
  const int n = std::max(1, int(std::ceil(glm::length(b - a) / step)));
  std::vector<glm::dvec2> out;
  for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (double(i) / n));
  return out;
}

}  // namespace inkline::test
