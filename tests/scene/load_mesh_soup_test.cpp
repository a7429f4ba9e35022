// Tests for load_mesh_soup: on every input it must give what load_mesh gives, as plain data
// (soup_of(load_mesh(path).mesh)) with the same report: the sample meshes, hand-written
// non-manifold, degenerate and dropped faces in each format, and seeded random soups that
// take the direct path (pair_edges) and the OpenMesh one.
#include "scene/load_mesh.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/random.h"
#include "scene/pair_edges.h"

namespace inkline {
namespace {

namespace fs = std::filesystem;

std::string write_file(const std::string& name, const std::string& text) {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::path(testing::TempDir()) /
                       ("inkline-soup-" + std::to_string(::getpid()) + "-" +
                        std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// Expects load_mesh_soup(path) to be load_mesh(path) as plain data, field by field.
void expect_same_as_openmesh(const std::string& path) {
  SCOPED_TRACE(path);
  const LoadedMesh m = load_mesh(path);
  const MeshSoup want = soup_of(m.mesh);
  const LoadedSoup got = load_mesh_soup(path);
  ASSERT_EQ(got.soup.positions, want.positions);
  ASSERT_EQ(got.soup.faces, want.faces);
  ASSERT_EQ(got.soup.face_flags, want.face_flags);
  ASSERT_EQ(got.soup.edges.size(), want.edges.size());
  for (size_t e = 0; e < want.edges.size(); ++e) {
    const SoupEdge &a = got.soup.edges[e], &b = want.edges[e];
    ASSERT_TRUE(a.v0 == b.v0 && a.v1 == b.v1 && a.f0 == b.f0 && a.f1 == b.f1) << "edge " << e;
  }
  EXPECT_EQ(got.report.faces_in_file, m.report.faces_in_file);
  EXPECT_EQ(got.report.degenerate_faces, m.report.degenerate_faces);
  EXPECT_EQ(got.report.non_manifold_faces, m.report.non_manifold_faces);
  EXPECT_EQ(got.report.bad_index_faces, m.report.bad_index_faces);
  EXPECT_EQ(got.report.too_few_corners_faces, m.report.too_few_corners_faces);
  EXPECT_EQ(got.report.repeated_vertex_faces, m.report.repeated_vertex_faces);
}

TEST(load_mesh_soup, sample_meshes_load_as_openmesh_loads_them) {
  const fs::path dir = fs::path(INKLINE_SOURCE_DIR) / "samples/meshes";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is missing: run samples/fetch-meshes.sh first";
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".off") expect_same_as_openmesh(entry.path().string()), ++n;
  EXPECT_GE(n, 9);
}

TEST(load_mesh_soup, non_manifold_degenerate_and_dropped_faces_count_as_openmesh_counts) {
  // A fin (three faces on an edge), a bowtie (two fans at one vertex), a face against the
  // others' orientation, collinear and coincident corners, and every dropped kind.
  expect_same_as_openmesh(write_file("fin.off",
                                     "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n"
                                     "3 0 1 2\n3 1 0 3\n3 0 1 4\n"));
  expect_same_as_openmesh(write_file("bowtie.off",
                                     "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n"
                                     "3 0 1 2\n3 0 3 4\n"));
  expect_same_as_openmesh(write_file("flipped.off",
                                     "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                                     "3 0 1 2\n3 0 1 3\n"));
  expect_same_as_openmesh(write_file("degenerate.off",
                                     "OFF\n8 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.5 0.5 1\n1 1 1\n"
                                     "2 2 2\n2 2 2\n3 0 1 2\n3 3 4 5\n3 6 1 7\n"));
  expect_same_as_openmesh(write_file("dropped.off",
                                     "OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                                     "3 0 1 2\n2 0 1\n3 0 1 9\n3 1 1 3\n4 1 3 2 0\n"));
  expect_same_as_openmesh(write_file("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
  expect_same_as_openmesh(write_file("tet.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                     "property float y\nproperty float z\nelement face 4\n"
                                     "property list uchar int vertex_indices\nend_header\n"
                                     "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
  // STL: a fin, whose detached face's vertex copies come between the file's vertices.
  expect_same_as_openmesh(write_file("fin.stl",
                                     "solid s\n"
                                     "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
                                     "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 0 0 0\nvertex 0 -1 0\nendloop\nendfacet\n"
                                     "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                                     "facet normal 0 0 1\nouter loop\nvertex 2 0 0\nvertex 3 0 0\nvertex 2 1 0\nendloop\nendfacet\n"
                                     "endsolid s\n"));
}

TEST(load_mesh_soup, errors_are_load_mesh_errors) {
  for (const std::string& text : {std::string("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"),
                                  std::string("OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n")}) {
    const std::string path = write_file("bad.off", text);
    std::string want, got;
    try { load_mesh(path); } catch (const InputError& e) { want = e.what(); }
    try { load_mesh_soup(path); } catch (const InputError& e) { got = e.what(); }
    EXPECT_FALSE(want.empty());
    EXPECT_EQ(got, want);
  }
}

/// The faces of an icosahedron-like closed surface: a UV sphere of `rings` × `sectors`.
struct Surface {
  std::vector<std::string> vertices;
  std::vector<std::array<int, 3>> faces;
};

Surface uv_sphere(int rings, int sectors) {
  Surface s;
  s.vertices.push_back("0 0 1");
  for (int r = 1; r < rings; ++r)
    for (int k = 0; k < sectors; ++k) {
      const double a = 3.14159265358979 * r / rings, b = 2 * 3.14159265358979 * k / sectors;
      std::ostringstream o;
      o << std::sin(a) * std::cos(b) << " " << std::sin(a) * std::sin(b) << " " << std::cos(a);
      s.vertices.push_back(o.str());
    }
  s.vertices.push_back("0 0 -1");
  auto at = [&](int r, int k) { return 1 + (r - 1) * sectors + (k % sectors); };
  const int south = int(s.vertices.size()) - 1;
  for (int k = 0; k < sectors; ++k) {
    s.faces.push_back({0, at(1, k), at(1, k + 1)});
    s.faces.push_back({south, at(rings - 1, k + 1), at(rings - 1, k)});
    for (int r = 1; r + 1 < rings; ++r) {
      s.faces.push_back({at(r, k), at(r + 1, k), at(r + 1, k + 1)});
      s.faces.push_back({at(r, k), at(r + 1, k + 1), at(r, k + 1)});
    }
  }
  return s;
}

TEST(load_mesh_soup, random_orders_and_subsets_of_a_closed_surface_load_as_openmesh_loads_them) {
  // Faces in a random order with their corners rotated at random: vertices pass through
  // several fans before they close, where OpenMesh re-links its half-edges. Some faces
  // left out, some flipped or repeated: the OpenMesh path. Both paths must be taken.
  const Surface s = uv_sphere(4, 5);
  SplitMix64 rng(17);
  int direct = 0, openmesh = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<std::array<int, 3>> faces = s.faces;
    for (size_t i = faces.size(); i > 1; --i) std::swap(faces[i - 1], faces[rng.next() % i]);
    std::vector<std::array<int, 3>> kept;
    for (auto f : faces) {
      const int turn = int(rng.next() % 3);
      std::rotate(f.begin(), f.begin() + turn, f.end());
      const uint64_t what = rng.next() % 40;
      if (trial % 2 == 1 && what < 4) continue;                     // left out
      if (trial % 3 == 2 && what == 4) std::swap(f[1], f[2]);      // flipped
      kept.push_back(f);
      if (trial % 5 == 4 && what == 5) kept.push_back(f);          // repeated
    }
    std::ostringstream off;
    off << "OFF\n" << s.vertices.size() << " " << kept.size() << " 0\n";
    for (const std::string& v : s.vertices) off << v << "\n";
    for (const auto& f : kept) off << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
    const std::string path = write_file("random.off", off.str());
    expect_same_as_openmesh(path);
    if (testing::Test::HasFatalFailure()) return;
    std::vector<glm::uvec3> t;
    for (const auto& f : kept) t.emplace_back(f[0], f[1], f[2]);
    std::vector<SoupEdge> edges;
    (pair_edges(s.vertices.size(), t, edges) ? direct : openmesh)++;
  }
  EXPECT_GT(direct, 100);
  EXPECT_GT(openmesh, 50);
}

}  // namespace
}  // namespace inkline
