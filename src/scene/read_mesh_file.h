#pragma once
// Reading a mesh file into plain data: its vertex positions and its polygons, with the faces
// that had to be dropped counted by reason. One small reader per format (read_off.cpp,
// read_obj.cpp, read_ply.cpp, read_stl.cpp); OpenMesh only builds the topology afterwards
// (load_mesh.cpp). Every reader runs in time and memory linear in the file's size.
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace inkline {

/// Faces of a file that name vertices it cannot have: dropped, and counted here.
struct FacesDropped {
  size_t bad_index = 0;        // an index out of range or negative
  size_t too_few_corners = 0;  // 0, 1 or 2 corners
  size_t repeated_vertex = 0;  // one vertex twice (STL: two corners at one point)
};

/// What a mesh file holds, in the order it holds it.
struct MeshFile {
  /// Vertex positions in the file's units, each coordinate rounded to single precision as
  /// OpenMesh's readers rounded it (so that every mesh loads exactly as it used to).
  std::vector<glm::dvec3> positions;
  /// The polygons' vertex indices, one polygon after another; polygon p has the corners
  /// corners[p == 0 ? 0 : ends[p - 1]] up to corners[ends[p]].
  std::vector<uint32_t> corners;
  std::vector<size_t> ends;
  /// STL: how many vertices the mesh has when polygon p is added (those of every triangle up
  /// to p, dropped ones included), as OpenMesh's STL reader added each vertex just before
  /// the first face that uses it. Empty: all vertices come first. (It decides where the
  /// copies of the vertices of a non-manifold face go.)
  std::vector<uint32_t> vertices_before;
  /// OBJ: a face that names a vertex twice keeps its first mention of it, as OpenMesh's OBJ
  /// reader did; other formats drop such a face. (A reader's request to read_mesh_file.)
  bool remove_repeated_corners = false;
  FacesDropped dropped;

  size_t n_polygons() const { return ends.size(); }
  /// Appends a polygon whose corners the reader pushed onto corners since the last one.
  void end_polygon() { ends.push_back(corners.size()); }
};

/// Reads an OFF, OBJ, PLY or STL file (by its extension, in any case). Throws InputError
/// naming the file (and for text formats the line) and the problem: missing or not a
/// regular file, larger than limits::kMaxMeshFileBytes, an unknown format, a malformed,
/// truncated or inconsistent header or body, a count larger than the file can hold or than
/// limits::kMaxMeshVertices / kMaxMeshFaces, a line longer than limits::kMaxMeshLineBytes, a
/// NUL byte in a text format, a non-finite coordinate or one beyond
/// limits::kMaxMeshCoordinate, a vertex in more than limits::kMaxFacesPerVertex triangles.
/// Faces that name no vertex, have fewer than 3 corners or repeat a vertex are dropped and
/// counted in MeshFile::dropped; every polygon left has 3 or more distinct, valid corners.
MeshFile read_mesh_file(const std::string& path);

}  // namespace inkline
