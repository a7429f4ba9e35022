// Tests for the mesh readers (read_mesh_file and its per-format readers): each format and
// variant the readers accept, what they drop and count, and that load_mesh builds exactly
// the mesh OpenMesh's own readers built from the same file (the sample meshes written in
// every format by OpenMesh's writers).
#include "scene/read_mesh_file.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/random.h"
#include "scene/load_mesh.h"
#include "support/scenes.h"

namespace inkline {
namespace {

namespace fs = std::filesystem;

std::string write_file(const std::string& dir_name, const std::string& name,
                       const std::string& content) {
  const std::string path = test::fresh_dir("read-mesh-" + dir_name) + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

/// The polygons of f as lists of vertex indices.
std::vector<std::vector<uint32_t>> polygons(const MeshFile& f) {
  std::vector<std::vector<uint32_t>> out;
  size_t begin = 0;
  for (const size_t end : f.ends) {
    out.emplace_back(f.corners.begin() + long(begin), f.corners.begin() + long(end));
    begin = end;
  }
  return out;
}

using Polygons = std::vector<std::vector<uint32_t>>;

/// Bytes of 32-bit values in either byte order.
template <typename T>
std::string bytes(std::initializer_list<T> v, bool big_endian = false) {
  std::string s;
  for (T x : v) {
    char b[sizeof(T)];
    std::memcpy(b, &x, sizeof(T));
    if (big_endian) std::reverse(b, b + sizeof(T));
    s.append(b, sizeof(T));
  }
  return s;
}

// A unit square as two triangles and the same square as a quad, in each format.
const std::vector<glm::dvec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

TEST(read_mesh_file, off_comments_colours_and_counts_on_the_keyword_line) {
  const std::string path = write_file(
      "off", "a.off",
      "# leading comment\n"
      "COFF 4 2 0 # counts on the keyword's line\n"
      "\n"
      "0 0 0 255 0 0 255\n"
      "1 0 0 255 0 0 255 # trailing comment\n"
      "# a comment longer than 256 characters: " + std::string(300, 'x') + "\n"
      "1 1 0 255 0 0 255\r\n"
      "0 1 0 255 0 0 255\n"
      "3 0 1 2 1 0 0\n"
      "3\t0  2 3\n");
  const MeshFile f = read_mesh_file(path);
  EXPECT_EQ(f.positions, kSquare);
  EXPECT_EQ(polygons(f), (Polygons{{0, 1, 2}, {0, 2, 3}}));
}

TEST(read_mesh_file, coordinates_are_single_precision_as_openmesh_read_them) {
  const std::string path = write_file("precision", "a.off",
                                      "OFF\n3 1 0\n0.1 +2.5 -1e-50\n1e38 -1e38 1e-40\n0 1 0\n3 0 1 2\n");
  const MeshFile f = read_mesh_file(path);
  EXPECT_EQ(f.positions[0].x, double(0.1f));
  EXPECT_EQ(f.positions[0].y, 2.5);
  EXPECT_EQ(f.positions[0].z, 0.0);
  EXPECT_TRUE(std::signbit(f.positions[0].z)) << "-1e-50 rounds to -0";
  EXPECT_EQ(f.positions[1].x, double(1e38f));
  EXPECT_EQ(f.positions[1].y, double(-1e38f));
  EXPECT_EQ(f.positions[1].z, double(1e-40f)) << "a subnormal float, as strtof gives it";
}

TEST(read_mesh_file, binary_off_in_both_byte_orders) {
  const std::string floats_le = bytes<float>({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  const std::string floats_be = bytes<float>({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, true);
  // Little-endian as OpenMesh writes it; big-endian as Geomview's specification has it, each
  // face ending with its colour (here 0 components, then 3).
  const std::string le = "OFF BINARY\n" + bytes<int32_t>({4, 1, 0}) + floats_le +
                         bytes<int32_t>({4, 0, 1, 2, 3});
  const std::string be = "OFF BINARY\n" + bytes<int32_t>({4, 2, 0}, true) + floats_be +
                         bytes<int32_t>({3, 0, 1, 2, 0, 3, 0, 2, 3, 3}, true) +
                         bytes<float>({1, 0, 0}, true);
  MeshFile f = read_mesh_file(write_file("binoff-le", "le.off", le));
  EXPECT_EQ(f.positions, kSquare);
  EXPECT_EQ(polygons(f), (Polygons{{0, 1, 2, 3}}));
  f = read_mesh_file(write_file("binoff-be", "be.off", be));
  EXPECT_EQ(f.positions, kSquare);
  EXPECT_EQ(polygons(f), (Polygons{{0, 1, 2}, {0, 2, 3}}));
}

TEST(read_mesh_file, obj_corner_forms_negative_indices_and_ignored_statements) {
  const std::string path = write_file("obj", "a.obj",
                                      "# comment\n"
                                      "mtllib /dev/zero\n"  // never opened
                                      "o square\ng part\ns 1\nusemtl none\n"
                                      "v 0 0 0\nv 1 0 0 1.0\nv 1 1 0 0.5 0.5 0.5\n"
                                      "vt 0 0\nvn 0 0 1\n"
                                      "f 1/1 2/1/1 3//1\n"
                                      "v 0 1 0\n"
                                      "f -4 -2 -1 # the last three vertices so far, and -4\n"
                                      "l 1 2\np 1\n"
                                      "f 1 2 2 3\n");  // the repeat is left out, as OpenMesh did
  const MeshFile f = read_mesh_file(path);
  EXPECT_EQ(f.positions, kSquare);
  EXPECT_EQ(polygons(f), (Polygons{{0, 1, 2}, {0, 2, 3}, {0, 1, 2}}));
  EXPECT_EQ(f.dropped.repeated_vertex, 0u);
}

TEST(read_mesh_file, ply_any_scalar_type_either_byte_order_and_skipped_elements) {
  const std::string header =
      "element vertex 4\nproperty uchar red\nproperty int x\nproperty double y\n"
      "property float z\nproperty list uchar float extra\n"
      "element edge 2\nproperty int a\nproperty int b\n"
      "element face 1\nproperty uchar flags\nproperty list ushort uint vertex_index\n"
      "element material 1000000000000000\n"  // no properties: nothing to skip
      "end_header\n";
  std::string ascii = "ply\nformat ascii 1.0\ncomment made by hand\n" + header +
                      "7 0 0 0 0\n7 1 0 0 2 1.5 2.5\n7 1 1 0 0\n7 0 1 0 1 9\n"
                      "0 1\n1 2\n"
                      "1 4 0 1 2 3\n";
  MeshFile f = read_mesh_file(write_file("ply-ascii", "a.ply", ascii));
  EXPECT_EQ(f.positions, kSquare);
  EXPECT_EQ(polygons(f), (Polygons{{0, 1, 2, 3}}));
  for (const bool big : {false, true}) {
    std::string body;
    const std::vector<std::array<int, 3>> xyz = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    for (const auto& p : xyz) {
      body += char(7) + bytes<int32_t>({p[0]}, big) + bytes<double>({double(p[1])}, big) +
              bytes<float>({float(p[2])}, big) + char(1) + bytes<float>({5}, big);
    }
    body += bytes<int32_t>({0, 1, 1, 2}, big);
    body += char(0) + bytes<uint16_t>({4}, big) + bytes<uint32_t>({0, 1, 2, 3}, big);
    const std::string file = "ply\r\nformat " +
                             std::string(big ? "binary_big_endian" : "binary_little_endian") +
                             " 1.0\r\n" + header + body;
    f = read_mesh_file(write_file(big ? "ply-be" : "ply-le", "b.ply", file));
    EXPECT_EQ(f.positions, kSquare) << big;
    EXPECT_EQ(polygons(f), (Polygons{{0, 1, 2, 3}})) << big;
  }
}

TEST(read_mesh_file, stl_ascii_and_binary_merge_corners_in_order_of_appearance) {
  const std::string ascii =
      "solid square\n"
      "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
      "      vertex 1 1 0\n    endloop\n  endfacet\n"
      "endsolid square\n"
      "SOLID second\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX -0 0 0\nVERTEX 1 1 0\nVERTEX 0 1 0\n"
      "ENDLOOP\nENDFACET\nENDSOLID\n";
  MeshFile f = read_mesh_file(write_file("stl-ascii", "a.stl", ascii));
  EXPECT_EQ(f.positions, kSquare);
  EXPECT_EQ(polygons(f), (Polygons{{0, 1, 2}, {0, 2, 3}})) << "-0 and 0 are one point";
  // Binary, its header starting with "solid" as some writers do: the size decides.
  std::string binary = "solid but binary" + std::string(64, ' ') + bytes<uint32_t>({2});
  binary += bytes<float>({0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0}) + std::string(2, '\0');
  binary += bytes<float>({0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 1, 0}) + std::string(2, '\0');
  f = read_mesh_file(write_file("stl-binary", "b.stl", binary));
  EXPECT_EQ(f.positions, kSquare);
  EXPECT_EQ(polygons(f), (Polygons{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(f.vertices_before, (std::vector<uint32_t>{3, 4}));
}

TEST(read_mesh_file, binary_stl_welds_many_corners_as_a_map_of_exact_points_would) {
  // 3000 triangles over a few hundred points on a grid (the weld's table grows many times),
  // some at -0, some a float's step apart (not one point): vertices numbered in order of
  // first appearance, as an ordered map of the exact coordinates numbers them.
  SplitMix64 rng(11);
  std::string binary = std::string(80, ' ') + bytes<uint32_t>({3000});
  std::map<std::array<float, 3>, uint32_t> numbered;
  std::vector<uint32_t> want_corners, want_before;
  std::vector<glm::dvec3> want_positions;
  for (int t = 0; t < 3000; ++t) {
    std::array<std::array<float, 3>, 3> c;
    for (auto& p : c) {
      for (float& x : p) x = float(int(rng.next() % 8)) * 0.25f;
      if (rng.next() % 5 == 0) p[0] = std::nextafter(p[0], 10.0f);
      if (p[1] == 0.0f && rng.next() % 2 == 0) p[1] = -0.0f;
    }
    binary += bytes<float>({0, 0, 1}) + bytes<float>({c[0][0], c[0][1], c[0][2], c[1][0], c[1][1],
                                                       c[1][2], c[2][0], c[2][1], c[2][2]}) +
              std::string(2, '\0');
    for (auto p : c) {
      std::array<float, 3> key = p;
      for (float& x : key) x += 0.0f;  // -0 is +0
      const auto [it, added] = numbered.try_emplace(key, uint32_t(numbered.size()));
      if (added) want_positions.emplace_back(p[0], p[1], p[2]);
      want_corners.push_back(it->second);
    }
    want_before.push_back(uint32_t(numbered.size()));
  }
  const MeshFile f = read_mesh_file(write_file("stl-weld", "w.stl", binary));
  EXPECT_GT(f.positions.size(), 300u);
  EXPECT_EQ(f.positions, want_positions);
  // Triangles with a repeated point are dropped: compare the kept ones' corners by index.
  std::vector<uint32_t> kept;
  for (size_t t = 0; t < 3000; ++t) {
    const uint32_t* c = &want_corners[3 * t];
    if (c[0] != c[1] && c[1] != c[2] && c[0] != c[2]) kept.insert(kept.end(), c, c + 3);
  }
  EXPECT_EQ(f.corners, kept);
  EXPECT_EQ(f.dropped.repeated_vertex, 3000 - kept.size() / 3);
}

TEST(read_mesh_file, faces_are_dropped_and_counted_by_reason) {
  const std::string path = write_file("drops", "a.off",
                                      "OFF\n4 8 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                                      "3 0 1 2\n"
                                      "3 0 1 4\n"         // out of range
                                      "3 0 -1 2\n"        // negative
                                      "3 0 1 99999999999999999999\n"  // beyond any mesh
                                      "2 0 1\n0\n"        // too few corners
                                      "4 0 1 2 0\n"       // a vertex twice
                                      "3 0 2 3\n");
  const MeshFile f = read_mesh_file(path);
  EXPECT_EQ(polygons(f), (Polygons{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(f.dropped.bad_index, 3u);
  EXPECT_EQ(f.dropped.too_few_corners, 2u);
  EXPECT_EQ(f.dropped.repeated_vertex, 1u);
  const LoadedMesh m = load_mesh(path);
  EXPECT_EQ(m.report.bad_index_faces, 3u);
  EXPECT_EQ(m.report.too_few_corners_faces, 2u);
  EXPECT_EQ(m.report.repeated_vertex_faces, 1u);
  EXPECT_EQ(m.mesh.n_faces(), 2u);
}

// The same vertices (bit for bit, in the same order), faces and non-manifold marks as
// OpenMesh's reader gave, for the sample meshes in every format OpenMesh writes, and for a
// mesh with non-manifold faces and polygons.
void expect_same_as_openmesh(const std::string& path) {
  SCOPED_TRACE(path);
  Mesh expected;
  expected.request_vertex_status();
  expected.request_edge_status();
  expected.request_face_status();
  OpenMesh::IO::Options opt;
  omerr().disable();
  ASSERT_TRUE(OpenMesh::IO::read_mesh(expected, path, opt));
  omerr().enable();
  const Mesh got = load_mesh(path).mesh;
  ASSERT_EQ(got.n_vertices(), expected.n_vertices());
  ASSERT_EQ(got.n_faces(), expected.n_faces());
  ASSERT_EQ(got.n_edges(), expected.n_edges());
  for (const auto vh : expected.vertices()) {
    ASSERT_EQ(std::memcmp(got.point(vh).data(), expected.point(vh).data(), sizeof(double) * 3), 0)
        << "vertex " << vh.idx();
    ASSERT_EQ(got.status(vh).fixed_nonmanifold(), expected.status(vh).fixed_nonmanifold());
  }
  for (const auto fh : expected.faces()) {
    std::vector<int> a, b;
    for (const auto vh : expected.fv_range(fh)) a.push_back(vh.idx());
    for (const auto vh : got.fv_range(fh)) b.push_back(vh.idx());
    ASSERT_EQ(a, b) << "face " << fh.idx();
    ASSERT_EQ(got.status(fh).fixed_nonmanifold(), expected.status(fh).fixed_nonmanifold());
  }
}

TEST(load_mesh, builds_the_mesh_openmesh_built) {
  const fs::path samples = fs::path(INKLINE_SOURCE_DIR) / "samples/meshes";
  if (!fs::exists(samples / "mech-holes-shark.off")) GTEST_SKIP() << "run samples/fetch-meshes.sh";
  const std::string dir = test::fresh_dir("read-mesh-openmesh");
  std::ofstream(dir + "/odd.off") << "OFF\n9 7 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n"
                                     "0.5 0.5 -1\n2 2 2\n3 2 2\n2 3 2\n"
                                     "3 0 1 4\n3 1 0 5\n4 0 1 2 3\n3 6 7 8\n4 3 2 1 0\n"
                                     "3 0 1 6\n5 4 3 2 1 0\n";
  expect_same_as_openmesh(dir + "/odd.off");
  for (const char* name : {"triceratops", "mech-holes-shark"}) {
    Mesh mesh;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, (samples / (std::string(name) + ".off")).string()));
    const std::string base = dir + "/" + name;
    using O = OpenMesh::IO::Options;
    const std::vector<std::pair<std::string, O>> files = {
        {base + ".off", O()},
        {base + "-binary.off", O(O::Binary)},
        {base + ".obj", O()},
        {base + ".ply", O()},
        {base + "-le.ply", O(O::Binary | O::LSB)},
        {base + "-be.ply", O(O::Binary | O::MSB)},
        {base + ".stl", O()},
        {base + "-binary.stl", O(O::Binary)}};
    for (const auto& [file, options] : files) {
      ASSERT_TRUE(OpenMesh::IO::write_mesh(mesh, file, options)) << file;
      expect_same_as_openmesh(file);
    }
  }
}

}  // namespace
}  // namespace inkline
