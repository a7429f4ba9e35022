// Hostile and malformed mesh files (the "Hardening" issue and what its fixes found): each is
// an InputError whose message is one line naming the file and the problem, and comes within
// a generous time; through the program, each exits 2 within 256 MB of address space and
// writes nothing.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/limits.h"
#include "scene/load_mesh.h"
#include "support/cli.h"
#include "support/scenes.h"

namespace inkline {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// How long loading a hostile file may take [s]: generous, for a loaded machine; before the
/// fixes these files took from 10 s to forever.
constexpr double kMaxSeconds = 2.0 * test::kSanitizerSlowdown;
/// The program's address space in the CLI cases [KiB]: 256 MB.
constexpr long kAddressSpaceKiB = 256 * 1024;

/// Little-endian bytes of 32-bit ints and floats, for binary files.
std::string le32(std::initializer_list<int32_t> v) {
  std::string s;
  for (int32_t x : v)
    for (int b = 0; b < 4; ++b) s += char((uint32_t(x) >> (8 * b)) & 0xff);
  return s;
}
std::string be32(std::initializer_list<int32_t> v) {
  std::string s;
  for (int32_t x : v)
    for (int b = 3; b >= 0; --b) s += char((uint32_t(x) >> (8 * b)) & 0xff);
  return s;
}
std::string le_floats(std::initializer_list<float> v) {
  std::string s;
  for (float f : v) {
    int32_t i;
    std::memcpy(&i, &f, 4);
    s += le32({i});
  }
  return s;
}

const std::string kTriangleOff = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";  // + a face line
const std::string kPlyVertices =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\n";
const std::string kStlFacetStart = "solid s\nfacet normal 0 0 1\nouter loop\n";

/// One OBJ face of n corners around vertex 1 (n + 1 vertices on a circle).
std::string obj_polygon(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += "v " + std::to_string(i) + " " + std::to_string(i * i % 7) + " 0\n";
  s += "f";
  for (int i = 1; i <= n; ++i) s += " " + std::to_string(i);
  return s + "\n";
}

/// n triangles that meet only at vertex 0: the case that makes OpenMesh's add_face quadratic.
std::string off_vertex_fan(int n) {
  std::string s = "OFF\n" + std::to_string(2 * n + 1) + " " + std::to_string(n) + " 0\n0 0 0\n";
  for (int i = 0; i < n; ++i) s += std::to_string(i + 1) + " 0 1\n" + std::to_string(i + 1) + " 1 1\n";
  for (int i = 0; i < n; ++i)
    s += "3 0 " + std::to_string(2 * i + 1) + " " + std::to_string(2 * i + 2) + "\n";
  return s;
}

/// A binary STL of two triangles, the second with a NaN corner.
std::string stl_with_nan() {
  std::string s(80, ' ');
  s += le32({2});
  s += le_floats({0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}) + std::string(2, '\0');
  s += le_floats({0, 0, 1, 0, 0, 0, std::nanf(""), 0, 0, 0, 1, 0}) + std::string(2, '\0');
  return s;
}

struct Hostile {
  const char* name;
  std::string file;      // written into the test folder
  std::string content;
  const char* expected;  // part of the message
};

std::vector<Hostile> hostile_cases() {
  return {
      // OFF counts: negative, overflowing, beyond the limits or the file, missing.
      {"off_negative_face_count", "a.off", "OFF\n4 -1 0\n", "negative face count -1"},
      {"off_negative_vertex_count", "a.off", "OFF\n-1 1 0\n", "negative vertex count -1"},
      {"off_overflowing_vertex_count", "a.off", "OFF\n99999999999999999999999 1 0\n",
       "vertex count '99999999999999999999999' is out of range"},
      {"off_vertex_count_over_limit", "a.off", "OFF\n100000000 0 0\n",
       "100000000 vertices, more than the 67108864"},
      {"off_counts_beyond_file", "a.off", "OFF\n1000000 1000000 0\n0 0 0\n",
       "truncated OFF: header says 1000000 vertices and 1000000 faces"},
      {"off_keyword_only", "a.off", "OFF\n", "no counts after the keyword"},
      {"off_only_comments", "a.off", "# nothing\n\n", "no OFF keyword"},
      {"off_not_off", "a.off", "FOO\n3 1 0\n", "expected the keyword OFF"},
      {"off_four_dimensional", "a.off", "4OFF\n3 1 0\n", "not supported"},
      // OFF faces and vertices.
      {"off_negative_corner_count", "a.off", kTriangleOff + "-1 0 1 3\n",
       "face 0 has a negative corner count -1"},
      {"off_corner_count_beyond_line", "a.off", kTriangleOff + "1000000 0 1 2\n\n",
       "face 0 lists 3 of its 1000000 corners"},
      {"off_non_numeric_index", "a.off", kTriangleOff + "3 0 1 x\n", "vertex index 'x'"},
      {"off_non_numeric_coordinate", "a.off", "OFF\n3 1 0\n0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n",
       "vertex 1: coordinate 'abc' is not a number"},
      {"off_nan", "a.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
       "vertex 1 has a non-finite coordinate 'nan'"},
      {"off_infinity", "a.off", "OFF\n3 1 0\n0 0 0\n1 0 -inf\n0 1 0\n3 0 1 2\n",
       "vertex 1 has a non-finite coordinate '-inf'"},
      {"off_finite_1e308", "a.off", "OFF\n3 1 0\n0 0 0\n1e308 0 0\n0 1 0\n3 0 1 2\n",
       "vertex 1: coordinate '1e308' is beyond"},
      {"off_beyond_coordinate_limit", "a.off", "OFF\n3 1 0\n0 0 0\n0 2e38 0\n0 1 0\n3 0 1 2\n",
       "beyond ±1e+38"},
      {"off_overflowing_coordinate", "a.off", "OFF\n3 1 0\n0 0 0\n0 1e999 0\n0 1 0\n3 0 1 2\n",
       "beyond ±1e+38"},
      {"off_nul_byte", "a.off", "OFF\n3 1 0\n0 0 0\n1 0" + std::string(1, '\0') + " 0\n0 1 0\n3 0 1 2\n",
       "a.off:4: a NUL byte"},
      {"off_no_face_left", "a.off", kTriangleOff + "3 0 1 7\n",
       "no faces (dropped: 1 naming a vertex the file does not have)"},
      {"off_only_short_faces", "a.off", kTriangleOff + "2 0 1\n",
       "no faces (dropped: 1 of fewer than 3 corners)"},
      {"off_only_repeating_faces", "a.off", kTriangleOff + "3 0 1 1\n",
       "no faces (dropped: 1 naming a vertex twice)"},
      // Binary OFF.
      {"off_binary_negative_counts", "a.off", "OFF BINARY\n" + le32({-5, -5, 0}),
       "negative vertex count -5"},
      {"off_binary_huge_counts", "a.off",
       "OFF BINARY\n" + le32({2147483647, 2147483647, 0}) + std::string(40, '\0'),
       "2147483647 vertices, more than the 67108864"},
      {"off_binary_counts_beyond_file", "a.off", "OFF BINARY\n" + le32({1000, 1000, 0}),
       "truncated binary OFF: header says 1000 vertices and 1000 faces"},
      {"off_binary_cut_face", "a.off",
       "OFF BINARY\n" + le32({3, 1, 0}) + le_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}) + le32({3, 0}),
       "truncated binary OFF: face 0 has 3 corners"},
      {"off_binary_negative_corners", "a.off",
       "OFF BINARY\n" + le32({3, 1, 0}) + le_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}) + le32({-1}),
       "face 0 has a negative corner count -1"},
      {"off_binary_big_endian_bad_colour", "a.off",
       "OFF BINARY\n" + be32({3, 1, 0}) + std::string(36, '\0') + be32({3, 0, 1, 2, 9}),
       "face 0 has a colour of 9 components"},
      {"off_binary_nan", "a.off",
       "OFF BINARY\n" + le32({3, 1, 0}) + le_floats({0, 0, 0, std::nanf(""), 0, 0, 0, 1, 0}) +
           le32({3, 0, 1, 2}),
       "vertex 1 has a non-finite coordinate"},
      // Over-long lines (the limit) and very many corners around one vertex.
      {"off_line_too_long", "a.off",
       "OFF\n#" + std::string(limits::kMaxMeshLineBytes, 'x') + "\n3 1 0\n",
       "a.off:2: line longer than 1048576 bytes"},
      {"off_vertex_in_too_many_faces", "a.off", off_vertex_fan(int(limits::kMaxFacesPerVertex) + 1),
       "vertex 0 is a corner of 1025 triangles, more than the 1024"},
      {"obj_huge_polygon", "a.obj", obj_polygon(2000),
       "vertex 0 is a corner of 1998 triangles, more than the 1024"},
      // OBJ.
      {"obj_bad_corner", "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n",
       "a.obj:4: face corner 'x' does not start with a vertex index"},
      {"obj_escapes_are_escaped", "a.obj", "v 0 0 0\nf 1\x1b[31m 2 3\n", "'1\\x1b[31m'"},
      {"obj_two_coordinates", "a.obj", "v 0 0\n", "vertex 0 has 2 coordinates, expected 3"},
      {"obj_infinity", "a.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n",
       "a.obj:3: vertex 2 has a non-finite coordinate 'inf'"},
      {"obj_no_face_left", "a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\nf -1 -2 -4\nf 0 1 2\n",
       "no faces (dropped: 3 naming a vertex the file does not have)"},
      {"obj_nul_byte", "a.obj", "v 0 0 0\nv" + std::string(1, '\0') + " 1 0 0\n", "a.obj:2: a NUL byte"},
      // PLY.
      {"ply_no_end_header", "a.ply", kPlyVertices + "0 0 0\n1 0 0\n0 1 0\n",
       "unknown PLY header line '0 0 0' (the header ends with end_header)"},
      {"ply_header_never_ends", "a.ply", "ply\nformat ascii 1.0\nelement vertex 3\n",
       "PLY header has no end_header line"},
      {"ply_trillion_vertices", "a.ply",
       "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n0 0 0\n",
       "1000000000000 vertices, more than the 67108864"},
      {"ply_2_31_vertices", "a.ply",
       "ply\nformat ascii 1.0\nelement vertex 2147483648\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n",
       "2147483648 vertices, more than the 67108864"},
      {"ply_negative_vertices", "a.ply", "ply\nformat ascii 1.0\nelement vertex -1\nend_header\n",
       "negative element count -1"},
      {"ply_vertices_beyond_file", "a.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n" + std::string(12, '\0'),
       "truncated PLY: header says 1000 'vertex' items of at least 12 bytes"},
      {"ply_unknown_type", "a.ply", kPlyVertices + "property fancy w\nend_header\n0 0 0 1\n",
       "a.ply:7: unknown PLY type 'fancy'"},
      {"ply_unknown_format", "a.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n",
       "unknown PLY format 'binary_middle_endian'"},
      {"ply_not_ply", "a.ply", "this is not a ply file\n", "not a PLY file"},
      {"ply_no_z", "a.ply",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
       "end_header\n0 0\n",
       "PLY vertex element has no property z"},
      {"ply_float_indices", "a.ply",
       kPlyVertices + "element face 1\nproperty list uchar float vertex_indices\nend_header\n"
                      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "vertex_indices is not a list of integers"},
      {"ply_ascii_list_beyond_file", "a.ply",
       kPlyVertices + "element face 1\nproperty list uint int vertex_indices\nend_header\n"
                      "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n",
       "truncated PLY: the file ends inside 'face' 0"},
      {"ply_binary_list_beyond_file", "a.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
       "property float y\nproperty float z\nelement face 1\nproperty list uint int vertex_indices\n"
       "end_header\n" + le_floats({0, 0, 0, 1, 0, 0, 0, 1, 0}) + le32({-1, 0, 1, 2}),
       "list count 4294967295 is more than the file holds"},
      {"ply_binary_nan", "a.ply",
       "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty double x\n"
       "property double y\nproperty double z\nend_header\n" + std::string(16, '\0') +
           std::string("\x7f\xf8\0\0\0\0\0\0", 8),
       "vertex 0 has a non-finite coordinate"},
      // STL.
      {"stl_ascii_cut_mid_facet", "a.stl",
       kStlFacetStart + "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n" +
           "facet normal 0 0 1\nouter loop\nvertex 0 0 0\n",
       "truncated ASCII STL: the file ends inside facet 1"},
      {"stl_ascii_no_endsolid", "a.stl",
       kStlFacetStart + "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n",
       "truncated ASCII STL: the file ends before 'endsolid'"},
      {"stl_ascii_four_vertices", "a.stl",
       kStlFacetStart + "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n",
       "a.stl:7: ASCII STL: facet 0 has more than 3 vertices"},
      {"stl_ascii_nan", "a.stl", kStlFacetStart + "vertex 0 0 0\nvertex NaN 0 0\n",
       "a.stl:5: facet 0 has a non-finite coordinate 'NaN'"},
      {"stl_binary_nan_in_second_triangle", "a.stl", stl_with_nan(),
       "triangle 1 has a non-finite coordinate"},
      {"stl_neither", "a.stl", "hello\n", "not an STL file"},
      {"stl_binary_wrong_size", "a.stl", std::string(80, '\0') + le32({1000}) + std::string(50, '\0'),
       "not an STL file: neither binary (84 + 50 bytes a triangle: the header's 1000 triangles "
       "take 50084 bytes, the file has 134) nor ASCII"},
      {"stl_solid_header_wrong_size", "a.stl", "solid" + std::string(75, ' ') + le32({1000}),
       "not an STL file: neither binary"},
      // Files that are not mesh files at all.
      {"empty", "a.off", "", "file is empty"},
      {"unknown_extension", "a.xyz", "0 0 0\n", "unknown mesh format '.xyz'"},
  };
}

/// A fresh folder holding the case's file; returns the file's path.
std::string write_case(const Hostile& c) {
  const std::string dir = test::fresh_dir(std::string("hostile-") + c.name);
  const std::string path = dir + "/" + c.file;
  std::ofstream(path, std::ios::binary) << c.content;
  return path;
}

/// The message load_mesh(path) throws as InputError ("" if it does not), and how long it
/// took [s].
std::pair<std::string, double> load_error(const std::string& path) {
  const auto start = Clock::now();
  std::string msg;
  try {
    load_mesh(path);
  } catch (const InputError& e) {
    msg = e.what();
  }
  return {msg, std::chrono::duration<double>(Clock::now() - start).count()};
}

void expect_one_line_naming(const std::string& msg, const std::string& path, const char* what) {
  EXPECT_NE(msg.find(path), std::string::npos) << "names the file: " << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  EXPECT_LT(msg.size(), 400u) << "a short message: " << msg;
}

class hostile_mesh : public testing::TestWithParam<Hostile> {};

TEST_P(hostile_mesh, is_an_input_error_in_time) {
  const Hostile& c = GetParam();
  const std::string path = write_case(c);
  const auto [msg, seconds] = load_error(path);
  expect_one_line_naming(msg, path, c.expected);
  EXPECT_LT(seconds, kMaxSeconds);
}

/// The program on a file, measured. The optimised build runs within kAddressSpaceKiB of
/// address space, so that any huge allocation fails at once; the sanitizer build cannot
/// (AddressSanitizer reserves terabytes of address space) and bounds its peak memory instead.
test::MeasuredRun render(const std::string& file, const std::string& dir) {
  return test::run_inkline_measured("render '" + file + "' -o out.svg", dir,
                                    10.0 * kMaxSeconds,
                                    test::kSanitized ? 0 : kAddressSpaceKiB);
}

void expect_refused(const test::MeasuredRun& r, const std::string& file, const std::string& dir,
                    const char* what) {
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  EXPECT_FALSE(fs::exists(dir + "/out.svg")) << "nothing is written";
  EXPECT_LT(r.seconds, kMaxSeconds);
  if (test::kSanitized) {
    EXPECT_LT(r.max_rss_kb, 2 * kAddressSpaceKiB);
  }
}

TEST_P(hostile_mesh, program_exits_2_in_256_mb_and_writes_nothing) {
  const Hostile& c = GetParam();
  const std::string path = write_case(c);
  const std::string dir = fs::path(path).parent_path().string();
  expect_refused(render(c.file, dir), c.file, dir, c.expected);
}

INSTANTIATE_TEST_SUITE_P(cases, hostile_mesh, testing::ValuesIn(hostile_cases()),
                         [](const auto& info) { return std::string(info.param.name); });

// A sparse 4 GB file of NUL bytes (no disk space) under every mesh extension: one line read
// used to grow without bound; now the first buffer of it shows a NUL byte.
TEST(hostile_mesh, sparse_4_gb_of_nul_bytes) {
  const std::string dir = test::fresh_dir("hostile-sparse");
  // STL tells binary from ASCII first: 4 GB is no binary STL, and NUL bytes no ASCII one.
  for (const auto& [name, expected] :
       std::vector<std::pair<std::string, const char*>>{{"z.off", "a NUL byte in a text mesh file"},
                                                        {"z.obj", "a NUL byte in a text mesh file"},
                                                        {"z.ply", "a NUL byte in a text mesh file"},
                                                        {"z.stl", "not an STL file"}}) {
    SCOPED_TRACE(name);
    const std::string path = dir + "/" + name;
    std::ofstream(path).close();
    fs::resize_file(path, uint64_t(4) << 30);
    const auto [msg, seconds] = load_error(path);
    expect_one_line_naming(msg, path, expected);
    EXPECT_LT(seconds, kMaxSeconds);
    expect_refused(render(name, dir), name, dir, expected);
    fs::remove(path);
  }
}

// A file larger than limits::kMaxMeshFileBytes is refused before any of it is read.
TEST(hostile_mesh, file_over_the_size_limit) {
  const std::string dir = test::fresh_dir("hostile-huge");
  const std::string path = dir + "/big.stl";
  std::ofstream(path).close();
  fs::resize_file(path, limits::kMaxMeshFileBytes + 1);
  const auto [msg, seconds] = load_error(path);
  expect_one_line_naming(msg, path, "4294967297 bytes, more than the 4294967296");
  EXPECT_LT(seconds, kMaxSeconds);
  fs::remove(path);
}

// A FIFO (opened without waiting for a writer), a folder and a device are not mesh files.
TEST(hostile_mesh, only_regular_files_are_read) {
  const std::string dir = test::fresh_dir("hostile-special");
  ASSERT_EQ(::mkfifo((dir + "/fifo.off").c_str(), 0600), 0);
  fs::create_directory(dir + "/folder.obj");
  fs::create_symlink("/dev/zero", dir + "/zero.ply");
  for (const char* name : {"fifo.off", "folder.obj", "zero.ply"}) {
    SCOPED_TRACE(name);
    const std::string path = dir + "/" + name;
    const auto [msg, seconds] = load_error(path);
    expect_one_line_naming(msg, path, "not a regular file");
    EXPECT_LT(seconds, kMaxSeconds);
    expect_refused(render(name, dir), name, dir, "not a regular file");
  }
}

// No output of OpenMesh's reaches the terminal, even for faces it cannot attach.
TEST(hostile_mesh, openmesh_stays_quiet) {
  const std::string dir = test::fresh_dir("hostile-quiet");
  std::ofstream(dir + "/fin.off") << "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n"
                                     "3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  const std::string cmd = "cd '" + dir + "' && '" INKLINE_BINARY
                          "' render fin.off --visibility exact -q -o out.svg 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string output;
  std::array<char, 4096> buf;
  for (size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) output.append(buf.data(), n);
  EXPECT_EQ(pclose(p), 0) << output;
  EXPECT_EQ(output, "");
}

}  // namespace
}  // namespace inkline
