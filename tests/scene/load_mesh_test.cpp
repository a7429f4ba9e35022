// Tests for load_mesh: known counts on CGAL's sample meshes (samples/fetch-meshes.sh) and
// small hand-written files for each format and each kind of bad input.
#include "scene/load_mesh.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <OpenMesh/Core/Utils/PropertyManager.hh>
#include <gtest/gtest.h>

#include "core/errors.h"

namespace inkline {
namespace {

namespace fs = std::filesystem;

/// A fresh, empty folder for one test's files.
fs::path fresh_dir() {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::path(testing::TempDir()) /
                       ("inkline-load-mesh-" + std::to_string(::getpid()) + "-" +
                        std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Writes text to a new file called name in a fresh folder; returns its path.
std::string write_file(const std::string& name, const std::string& text) {
  const fs::path path = fresh_dir() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// The message of the InputError that load_mesh(path) throws ("" if it does not throw).
std::string load_error(const std::string& path) {
  try {
    load_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

size_t count_border_edges(const Mesh& mesh) {
  size_t n = 0;
  for (const auto eh : mesh.edges()) n += mesh.is_boundary(eh) ? 1 : 0;
  return n;
}

/// Counts that a sample mesh must load with (measured once with this loader).
struct KnownCounts {
  const char* name;
  size_t vertices, faces, edges, border_edges;
};

/// The mesh file's name: test names cannot hold '-', so KnownCounts spells it '_'.
std::string file_name(std::string name) {
  std::replace(name.begin(), name.end(), '_', '-');
  return name;
}

class SampleMesh : public testing::TestWithParam<KnownCounts> {};

TEST_P(SampleMesh, loads_with_known_counts) {
  const KnownCounts& k = GetParam();
  const fs::path path = fs::path(INKLINE_SOURCE_DIR) / "samples/meshes" / (file_name(k.name) + ".off");
  if (!fs::exists(path))
    GTEST_SKIP() << path << " is missing: run samples/fetch-meshes.sh first";
  const LoadedMesh m = load_mesh(path.string());
  EXPECT_EQ(m.mesh.n_vertices(), k.vertices);
  EXPECT_EQ(m.mesh.n_faces(), k.faces);
  EXPECT_EQ(m.mesh.n_edges(), k.edges);
  EXPECT_EQ(count_border_edges(m.mesh), k.border_edges);
  EXPECT_EQ(m.report.faces_in_file, k.faces);
  EXPECT_EQ(m.report.degenerate_faces, 0u);
  EXPECT_EQ(m.report.non_manifold_faces, 0u);
  EXPECT_EQ(m.report.bad_index_faces, 0u);
  EXPECT_EQ(m.report.too_few_corners_faces, 0u);
  EXPECT_EQ(m.report.repeated_vertex_faces, 0u);
}

// Measured with this loader; the border counts agree with docs/design.md. The closed genus-0
// meshes satisfy V - E + F = 2.
INSTANTIATE_TEST_SUITE_P(load_mesh, SampleMesh,
                         testing::Values(KnownCounts{"triceratops", 2832, 5660, 8490, 0},
                                         KnownCounts{"fandisk", 6475, 12946, 19419, 0},
                                         KnownCounts{"mushroom", 2337, 4608, 6944, 64},
                                         KnownCounts{"cow", 2904, 5804, 8706, 0},
                                         KnownCounts{"elephant", 2775, 5558, 8337, 0},
                                         KnownCounts{"armadillo", 26002, 52000, 78000, 0},
                                         KnownCounts{"bunny00", 37706, 75408, 113112, 0},
                                         KnownCounts{"mech_holes_shark", 5246, 10192, 15440, 304},
                                         KnownCounts{"ChineseDragon_10kv", 10000, 19994, 29994, 6}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(load_mesh, degenerate_property_is_persistent_and_false_on_normal_faces) {
  const std::string path = write_file("tri.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  LoadedMesh m = load_mesh(path);
  ASSERT_TRUE((OpenMesh::hasProperty<OpenMesh::FaceHandle, bool>(m.mesh, "inkline:degenerate")));
  auto degenerate = OpenMesh::getProperty<OpenMesh::FaceHandle, bool>(m.mesh, "inkline:degenerate");
  EXPECT_FALSE(degenerate[m.mesh.face_handle(0)]);
  OpenMesh::FPropHandleT<bool> h;
  ASSERT_TRUE(m.mesh.get_property_handle(h, "inkline:degenerate"));
  EXPECT_TRUE(m.mesh.property(h).persistent());
  EXPECT_EQ(m.report.degenerate_faces, 0u);
}

TEST(load_mesh, collinear_and_coincident_faces_are_counted_and_marked) {
  // Face 0 is fine, face 1 has three collinear corners, face 2 two coincident corners.
  // (Coincident corners must be distinct vertices at one place: OpenMesh itself refuses a
  // face that repeats a vertex index.)
  const std::string path = write_file("degenerate.off",
                                      "OFF\n8 3 0\n"
                                      "0 0 0\n1 0 0\n0 1 0\n"
                                      "0 0 1\n0.5 0.5 1\n1 1 1\n"
                                      "2 2 2\n2 2 2\n"
                                      "3 0 1 2\n3 3 4 5\n3 6 1 7\n");
  LoadedMesh m = load_mesh(path);
  EXPECT_EQ(m.mesh.n_faces(), 3u);
  EXPECT_EQ(m.report.degenerate_faces, 2u);
  auto degenerate = OpenMesh::getProperty<OpenMesh::FaceHandle, bool>(m.mesh, "inkline:degenerate");
  EXPECT_FALSE(degenerate[m.mesh.face_handle(0)]);
  EXPECT_TRUE(degenerate[m.mesh.face_handle(1)]);
  EXPECT_TRUE(degenerate[m.mesh.face_handle(2)]);
}

TEST(load_mesh, nearly_collinear_face_is_not_degenerate) {
  // The exact predicate sees the 1e-12 offset that a tolerance-based test would miss.
  const std::string path =
      write_file("thin.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0.5 1e-12 0\n3 0 1 2\n");
  EXPECT_EQ(load_mesh(path).report.degenerate_faces, 0u);
}

TEST(load_mesh, third_face_on_an_edge_is_non_manifold) {
  // Three triangles share the edge 0-1; OpenMesh detaches the third one.
  const std::string path = write_file("fin.off",
                                      "OFF\n5 3 0\n"
                                      "0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n"
                                      "3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  const LoadedMesh m = load_mesh(path);
  EXPECT_EQ(m.mesh.n_faces(), 3u);
  EXPECT_EQ(m.report.faces_in_file, 3u);
  EXPECT_EQ(m.report.non_manifold_faces, 1u);
  EXPECT_TRUE(m.mesh.status(m.mesh.face_handle(2)).fixed_nonmanifold());
  EXPECT_EQ(m.mesh.n_vertices(), 8u);  // the detached face got three vertices of its own
}

TEST(load_mesh, obj_quad_becomes_two_triangles) {
  const std::string path = write_file("quad.obj",
                                      "# a unit square\n"
                                      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                      "f 1 2 3 4\n");
  const LoadedMesh m = load_mesh(path);
  EXPECT_EQ(m.mesh.n_vertices(), 4u);
  EXPECT_EQ(m.mesh.n_faces(), 2u);
  EXPECT_EQ(m.report.faces_in_file, 2u);
  EXPECT_EQ(m.report.degenerate_faces, 0u);
}

TEST(load_mesh, ascii_ply_tetrahedron) {
  const std::string path = write_file("tet.ply",
                                      "ply\nformat ascii 1.0\n"
                                      "element vertex 4\n"
                                      "property float x\nproperty float y\nproperty float z\n"
                                      "element face 4\n"
                                      "property list uchar int vertex_indices\n"
                                      "end_header\n"
                                      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const LoadedMesh m = load_mesh(path);
  EXPECT_EQ(m.mesh.n_vertices(), 4u);
  EXPECT_EQ(m.mesh.n_faces(), 4u);
  EXPECT_EQ(m.mesh.n_edges(), 6u);
  EXPECT_EQ(count_border_edges(m.mesh), 0u);
}

TEST(load_mesh, ascii_stl_two_triangles_share_vertices) {
  const std::string path = write_file("square.stl",
                                      "solid square\n"
                                      "facet normal 0 0 1\nouter loop\n"
                                      "vertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
                                      "endloop\nendfacet\n"
                                      "facet normal 0 0 1\nouter loop\n"
                                      "vertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\n"
                                      "endloop\nendfacet\n"
                                      "endsolid square\n");
  const LoadedMesh m = load_mesh(path);
  EXPECT_EQ(m.mesh.n_faces(), 2u);
  EXPECT_EQ(m.mesh.n_vertices(), 4u);  // STL corners are merged into shared vertices
  EXPECT_EQ(count_border_edges(m.mesh), 4u);
}

TEST(load_mesh, nan_vertex_is_an_error) {
  const std::string path =
      write_file("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("vertex 1 has a non-finite coordinate"), std::string::npos) << msg;
}

TEST(load_mesh, infinite_vertex_is_an_error) {
  const std::string path =
      write_file("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n");
  EXPECT_NE(load_error(path).find("vertex 2 has a non-finite coordinate"), std::string::npos)
      << load_error(path);
}

TEST(load_mesh, nan_in_ascii_ply_is_an_error) {
  const std::string path = write_file("nan.ply",
                                      "ply\nformat ascii 1.0\n"
                                      "element vertex 3\n"
                                      "property float x\nproperty float y\nproperty float z\n"
                                      "element face 1\n"
                                      "property list uchar int vertex_indices\n"
                                      "end_header\n"
                                      "0 0 0\n1 0 0\n0 1 -nan\n3 0 1 2\n");
  EXPECT_NE(load_error(path).find("vertex 2 has a non-finite coordinate"), std::string::npos)
      << load_error(path);
}

TEST(load_mesh, empty_file_is_an_error) {
  const std::string path = write_file("empty.off", "");
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("empty"), std::string::npos) << msg;
}

TEST(load_mesh, mesh_without_faces_is_an_error) {
  const std::string path = write_file("points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find("no faces"), std::string::npos) << msg;
}

TEST(load_mesh, truncated_off_is_an_error) {
  const std::string path = write_file("cut.off",
                                      "OFF\n# a comment line\n4 4 0\n"
                                      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                      "3 0 2 1\n3 0 1 3\n3 0 3");  // cut mid-face
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated OFF: header says 4 faces, file has 2"), std::string::npos) << msg;
}

TEST(load_mesh, off_truncated_in_vertices_is_an_error) {
  // Too short for its counts: refused before anything is read or allocated.
  std::string path = write_file("cutv.off", "COFF 4 4 0\n0 0 0\n1 0 0\n");
  std::string msg = load_error(path);
  EXPECT_NE(msg.find("cutv.off:1: truncated OFF: header says 4 vertices and 4 faces, at least 32 "
                     "bytes, and only 12 follow"),
            std::string::npos)
      << msg;
  // Long enough (a comment), but the vertices stop.
  path = write_file("cutv.off", "OFF 4 1 0\n0 0 0\n1 0 0\n# a comment to fill the file up\n");
  msg = load_error(path);
  EXPECT_NE(msg.find("truncated OFF: header says 4 vertices, file has 2"), std::string::npos)
      << msg;
}

TEST(load_mesh, missing_file_and_unknown_extension_are_errors) {
  const std::string missing = (fresh_dir() / "nowhere.off").string();
  EXPECT_NE(load_error(missing).find(missing), std::string::npos);
  EXPECT_NE(load_error(missing).find("no such file"), std::string::npos);

  const std::string odd = write_file("mesh.xyz", "0 0 0\n");
  EXPECT_NE(load_error(odd).find("unknown mesh format"), std::string::npos) << load_error(odd);
}

TEST(load_mesh, garbage_is_an_error) {
  const std::string path = write_file("garbage.ply", "this is not a ply file\n");
  const std::string msg = load_error(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
}

}  // namespace
}  // namespace inkline
