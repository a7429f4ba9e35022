#include "core/errors.h"
#include "scene/read_mesh_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/limits.h"
#include "scene/mesh_readers.h"
#include "scene/mesh_values.h"

namespace inkline {
namespace {

/// The extension of path, lower case, without the dot ("" if none).
std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// Drops (and counts) the polygons that cannot be faces: fewer than 3 corners, an index
/// that names no vertex, a vertex named twice (OBJ: the repeats are left out first). One
/// pass; `seen` marks the vertices of the polygon at hand.
void keep_valid_polygons(MeshFile& f) {
  const size_t n = f.positions.size();
  std::vector<size_t> seen(n, SIZE_MAX);  // the last polygon each vertex was a corner of
  size_t begin = 0, kept_corners = 0, kept = 0;
  const bool staged = !f.vertices_before.empty();
  for (size_t p = 0; p < f.n_polygons(); ++p) {
    const size_t end = f.ends[p];
    const size_t first = kept_corners;
    bool bad = false, repeated = false;
    for (size_t i = begin; i < end && !bad; ++i) bad = f.corners[i] >= n;
    if (end - begin < 3) {
      ++f.dropped.too_few_corners;
    } else if (bad) {
      ++f.dropped.bad_index;
    } else {
      for (size_t i = begin; i < end; ++i) {
        const uint32_t v = f.corners[i];
        if (seen[v] == p) {
          repeated = true;
          if (!f.remove_repeated_corners) break;
          continue;
        }
        seen[v] = p;
        f.corners[kept_corners++] = v;
      }
      if (repeated && (!f.remove_repeated_corners || kept_corners - first < 3)) {
        ++f.dropped.repeated_vertex;
        kept_corners = first;
      } else {
        if (staged) f.vertices_before[kept] = f.vertices_before[p];
        f.ends[kept++] = kept_corners;
      }
    }
    begin = end;
  }
  f.corners.resize(kept_corners);
  f.ends.resize(kept);
  if (staged) f.vertices_before.resize(kept);
}

/// Throws when the polygons, fanned into triangles as OpenMesh fans them (corner 0 with
/// each pair of neighbours), make more than kMaxMeshFaces triangles or put a vertex into
/// more than kMaxFacesPerVertex of them.
void check_triangles(const MeshInput& in, const MeshFile& f) {
  std::vector<uint32_t> triangles_at(f.positions.size(), 0);
  size_t begin = 0, triangles = 0;
  for (const size_t end : f.ends) {
    const size_t k = end - begin;
    triangles += k - 2;
    triangles_at[f.corners[begin]] += uint32_t(k - 2);
    triangles_at[f.corners[begin + 1]] += 1;
    triangles_at[f.corners[end - 1]] += 1;
    for (size_t i = begin + 2; i + 1 < end; ++i) triangles_at[f.corners[i]] += 2;
    begin = end;
  }
  if (triangles > limits::kMaxMeshFaces)
    in.fail("the polygons make " + std::to_string(triangles) + " triangles, more than the " +
            std::to_string(limits::kMaxMeshFaces) + " a mesh may have");
  const auto most = std::max_element(triangles_at.begin(), triangles_at.end());
  if (most != triangles_at.end() && *most > limits::kMaxFacesPerVertex)
    in.fail("vertex " + std::to_string(most - triangles_at.begin()) + " is a corner of " +
            std::to_string(*most) + " triangles, more than the " +
            std::to_string(limits::kMaxFacesPerVertex) + " one vertex may have");
}

}  // namespace

void check_mesh_counts(const MeshInput& in, uint64_t vertices, uint64_t faces) {
  auto fail = [&](const std::string& what) {
    if (in.line_number() > 0) in.fail_at_line(what);
    in.fail(what);
  };
  if (vertices > limits::kMaxMeshVertices)
    fail(std::to_string(vertices) + " vertices, more than the " +
         std::to_string(limits::kMaxMeshVertices) + " a mesh may have");
  if (faces > limits::kMaxMeshFaces)
    fail(std::to_string(faces) + " faces, more than the " + std::to_string(limits::kMaxMeshFaces) +
         " a mesh may have");
}

MeshFile read_mesh_file(const std::string& path) {
  MeshInput in(path);
  const std::string ext = extension_of(path);
  MeshFile f;
  if (ext == "off")
    f = read_off(in);
  else if (ext == "obj")
    f = read_obj(in);
  else if (ext == "ply")
    f = read_ply(in);
  else if (ext == "stl")
    f = read_stl(in);
  else
    in.fail("unknown mesh format " + quote("." + ext) + " (expected .off, .obj, .ply or .stl)");
  keep_valid_polygons(f);
  check_triangles(in, f);
  return f;
}

}  // namespace inkline
