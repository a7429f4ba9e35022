// STL, binary and ASCII. Binary: an 80-byte header, a uint32 triangle count, and per
// triangle a normal, three corners (12 little-endian floats) and 2 attribute bytes; a file
// is binary when its size is exactly 84 + 50 bytes per triangle, as OpenMesh told them apart.
// ASCII: "solid [name]", facets "facet normal nx ny nz / outer loop / vertex x y z (three
// times) / endloop / endfacet", "endsolid [name]" (keywords in any case; one or more solids).
// Corners at one point become one vertex, numbered in the order they first appear.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>

#include "core/errors.h"
#include "scene/mesh_readers.h"
#include "scene/mesh_values.h"

namespace inkline {
namespace {

/// The binary header: 80 bytes of anything and the triangle count [bytes].
constexpr uint64_t kBinaryHeaderBytes = 84;
/// One binary triangle: normal, three corners, attribute [bytes].
constexpr uint64_t kBinaryTriangleBytes = 50;
/// Where the triangle count is in the binary header [bytes].
constexpr size_t kBinaryCountOffset = 80;
/// Where the corners start in a binary triangle, after the normal [bytes].
constexpr size_t kBinaryCornersOffset = 12;
/// How much of the file is looked at to tell an ASCII STL [bytes].
constexpr size_t kAsciiPeekBytes = 4096;

using Corner = std::array<float, 3>;

/// The bits of a corner's coordinates, -0 made +0: two corners are one point when these
/// are equal.
std::array<uint32_t, 3> point_bits(const Corner& c) {
  std::array<uint32_t, 3> bits;
  for (size_t a = 0; a < 3; ++a) {
    const float v = c[a] + 0.0f;  // -0 becomes +0
    std::memcpy(&bits[a], &v, sizeof v);
  }
  return bits;
}

/// A hash of a point's bits (MurmurHash3's finalizer over the three words mixed).
uint64_t hash_bits(const std::array<uint32_t, 3>& b) {
  uint64_t h = (uint64_t(b[0]) << 32 | b[1]) * 0x9e3779b97f4a7c15ull ^ (uint64_t(b[2]) + 0x632be59bd9b4e019ull);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

/// Merges corners at one point into one vertex and adds the triangles to f: the vertices in
/// the order of their first corner, f.vertices_before as OpenMesh's reader added them. Two
/// corners are one point when their coordinates are equal as floats (-0 = +0), as OpenMesh
/// compared them (it also merged coordinates within FLT_MIN = 1.2e-38 of each other, which
/// only coordinates that small can be).
/// Linear: a hash table of the points met so far (open addressing, at most half full; each
/// slot keeps 32 bits of its point's hash, so that most other points are told apart there).
void merge_corners(const std::vector<Corner>& corners, MeshFile& f) {
  struct Slot {
    uint32_t vertex = kNoVertex;  // kNoVertex: empty
    uint32_t tag = 0;             // the hash's high 32 bits
  };
  const size_t n = corners.size();
  std::vector<std::array<uint32_t, 3>> vertex_bits;  // of each vertex made
  std::vector<Slot> table(64);
  auto same = [](const std::array<uint32_t, 3>& a, const std::array<uint32_t, 3>& b) {
    return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
  };
  auto insert = [&](uint32_t v) {  // v's point is not in the table
    const uint64_t h = hash_bits(vertex_bits[v]);
    size_t slot = size_t(h) & (table.size() - 1);
    while (table[slot].vertex != kNoVertex) slot = (slot + 1) & (table.size() - 1);
    table[slot] = {v, uint32_t(h >> 32)};
  };
  f.corners.reserve(n);
  f.ends.reserve(n / 3);
  f.vertices_before.reserve(n / 3);
  for (size_t i = 0; i < n; ++i) {
    const std::array<uint32_t, 3> bits = point_bits(corners[i]);
    const uint64_t h = hash_bits(bits);
    const uint32_t tag = uint32_t(h >> 32);
    size_t slot = size_t(h) & (table.size() - 1);
    uint32_t v = kNoVertex;
    for (; table[slot].vertex != kNoVertex; slot = (slot + 1) & (table.size() - 1))
      if (table[slot].tag == tag && same(vertex_bits[table[slot].vertex], bits)) {
        v = table[slot].vertex;
        break;
      }
    if (v == kNoVertex) {
      v = uint32_t(f.positions.size());
      f.positions.emplace_back(corners[i][0], corners[i][1], corners[i][2]);
      vertex_bits.push_back(bits);
      table[slot] = {v, tag};
      if (2 * vertex_bits.size() > table.size()) {  // grow: twice the size, all again
        table.assign(2 * table.size(), Slot{});
        for (uint32_t w = 0; w < uint32_t(vertex_bits.size()); ++w) insert(w);
      }
    }
    f.corners.push_back(v);
    if (i % 3 == 2) {
      f.end_polygon();
      f.vertices_before.push_back(uint32_t(f.positions.size()));
    }
  }
}

/// Binary STL of `triangles` triangles (its size already matches them).
MeshFile read_binary_stl(MeshInput& in, uint32_t triangles) {
  unsigned char head[kBinaryHeaderBytes];
  in.read_bytes(head, sizeof head, "the binary STL header");
  check_mesh_counts(in, 0, triangles);
  std::vector<Corner> corners;
  corners.reserve(size_t(triangles) * 3);
  unsigned char t[kBinaryTriangleBytes];
  for (uint32_t i = 0; i < triangles; ++i) {
    in.read_bytes(t, sizeof t, "triangle", i);
    for (size_t c = 0; c < 3; ++c) {
      Corner corner;
      for (size_t a = 0; a < 3; ++a) {
        const float v =
            load_scalar<float>(t + kBinaryCornersOffset + sizeof(float) * (3 * c + a), false);
        corner[a] = float(binary_coordinate(in, v, "triangle", i));
      }
      corners.push_back(corner);
    }
  }
  MeshFile f;
  merge_corners(corners, f);
  check_mesh_counts(in, f.positions.size(), 0);
  return f;
}

/// The first token of a line in lower case (the keywords' case does not matter).
std::string keyword_of(std::string_view token) {
  std::string k(token.substr(0, 16));
  for (char& c : k) c = char(std::tolower(static_cast<unsigned char>(c)));
  return k;
}

/// ASCII STL: one or more solids of facets, a statement per line.
MeshFile read_ascii_stl(MeshInput& in) {
  enum class State { outside, in_solid, in_facet, in_loop, after_loop };
  State state = State::outside;
  std::vector<Corner> corners;
  uint64_t facet = 0;       // facets begun
  size_t loop_corners = 0;  // of the facet at hand
  std::vector<std::string_view> t;
  std::string_view line;
  auto expect = [&](const char* what, std::string_view found) {
    in.fail_at_line("ASCII STL: expected " + std::string(what) + ", found " + quote(found));
  };
  while (in.next_line(line)) {
    split_tokens(line, t, '\0');
    if (t.empty()) continue;
    const std::string k = keyword_of(t[0]);
    switch (state) {
      case State::outside:
        if (k != "solid") expect("'solid' or the end of the file", t[0]);
        state = State::in_solid;
        break;
      case State::in_solid:
        if (k == "endsolid") {
          state = State::outside;
          break;
        }
        if (k != "facet") expect("'facet' or 'endsolid'", t[0]);
        check_mesh_counts(in, 0, ++facet);
        state = State::in_facet;
        break;
      case State::in_facet:
        if (k != "outer") expect("'outer loop'", t[0]);
        loop_corners = 0;
        state = State::in_loop;
        break;
      case State::in_loop:
        if (k == "endloop") {
          if (loop_corners != 3)
            in.fail_at_line("ASCII STL: facet " + std::to_string(facet - 1) + " has " +
                            std::to_string(loop_corners) + " vertices, expected 3");
          state = State::after_loop;
          break;
        }
        if (k != "vertex") expect("'vertex' or 'endloop'", t[0]);
        if (t.size() < 4 || loop_corners == 3)
          in.fail_at_line("ASCII STL: facet " + std::to_string(facet - 1) +
                          (loop_corners == 3 ? " has more than 3 vertices"
                                             : ": a vertex of fewer than 3 coordinates"));
        corners.push_back({float(text_coordinate(in, t[1], "facet", facet - 1)),
                           float(text_coordinate(in, t[2], "facet", facet - 1)),
                           float(text_coordinate(in, t[3], "facet", facet - 1))});
        ++loop_corners;
        break;
      case State::after_loop:
        if (k != "endfacet") expect("'endfacet'", t[0]);
        state = State::in_solid;
        break;
    }
  }
  if (state == State::in_solid) in.fail("truncated ASCII STL: the file ends before 'endsolid'");
  if (state != State::outside)
    in.fail("truncated ASCII STL: the file ends inside facet " + std::to_string(facet - 1));
  MeshFile f;
  merge_corners(corners, f);
  check_mesh_counts(in, f.positions.size(), 0);
  return f;
}

}  // namespace

MeshFile read_stl(MeshInput& in) {
  std::array<char, kAsciiPeekBytes> head{};
  const size_t got = in.peek(head.data(), head.size());
  uint32_t triangles = 0;
  if (got >= kBinaryHeaderBytes) {
    triangles = load_scalar<uint32_t>(
        reinterpret_cast<unsigned char*>(head.data()) + kBinaryCountOffset, false);
    if (kBinaryHeaderBytes + kBinaryTriangleBytes * uint64_t(triangles) == in.size())
      return read_binary_stl(in, triangles);
  }
  // ASCII: "solid" after any blank space, and no NUL byte in what was peeked.
  const std::string_view text(head.data(), got);
  const size_t start = text.find_first_not_of(" \t\r\n");
  const bool ascii = start != std::string_view::npos && keyword_of(text.substr(start, 5)) == "solid" &&
                     text.find('\0') == std::string_view::npos;
  if (!ascii)
    in.fail("not an STL file: neither binary (84 + 50 bytes a triangle: the header's " +
            std::to_string(triangles) + " triangles take " +
            std::to_string(kBinaryHeaderBytes + kBinaryTriangleBytes * uint64_t(triangles)) +
            " bytes, the file has " + std::to_string(in.size()) +
            ") nor ASCII (starting with 'solid', without NUL bytes)");
  return read_ascii_stl(in);
}

}  // namespace inkline
