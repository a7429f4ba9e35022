#pragma once
// The readers of each mesh format, for read_mesh_file. Each reads the whole file from in and
// returns its positions and polygons as they are; indices that name no vertex any mesh may
// have are kNoVertex, and read_mesh_file checks the rest. Each throws InputError (through in,
// so that the message names the file and, in text, the line) for a malformed file.
#include "scene/mesh_input.h"
#include "scene/read_mesh_file.h"

namespace inkline {

/// OFF: text ([ST][C][N]OFF, '#' comments), or binary ("OFF BINARY"): little-endian as
/// OpenMesh writes it, or big-endian as Geomview's OFF specification has it.
MeshFile read_off(MeshInput& in);
/// OBJ: "v x y z" and "f" lines (v, v/vt, v/vt/vn, v//vn, negative relative indices); every
/// other statement is ignored (material files are not opened).
MeshFile read_obj(MeshInput& in);
/// PLY: ascii, binary_little_endian or binary_big_endian; vertex x, y, z of any scalar type,
/// face lists vertex_indices or vertex_index; other elements and properties are skipped by
/// their declared sizes.
MeshFile read_ply(MeshInput& in);
/// STL: binary (exactly 84 + 50 bytes per triangle, as OpenMesh tells them apart) or ASCII;
/// corners at one point become one vertex.
MeshFile read_stl(MeshInput& in);

/// The smallest size of a value in a text file: one character and the space or line break
/// after it [bytes].
constexpr uint64_t kMinTextValueBytes = 2;
/// The smallest size of a text vertex: "0 0 0" and its line break [bytes].
constexpr uint64_t kMinTextVertexBytes = 3 * kMinTextValueBytes;
/// The smallest size of a text face: "0" (no corners) and its line break [bytes].
constexpr uint64_t kMinTextFaceBytes = kMinTextValueBytes;

/// Throws InputError (through in, at its current line if it has read one) when a file would
/// hold more vertices or faces than limits::kMaxMeshVertices and kMaxMeshFaces allow.
void check_mesh_counts(const MeshInput& in, uint64_t vertices, uint64_t faces);

}  // namespace inkline
