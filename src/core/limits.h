#pragma once
// Limits on what inkline accepts, named once. Input beyond them is refused with a message
// (bad input, exit 2) rather than allowed to exhaust memory or time.
#include <cstddef>
#include <cstdint>

namespace inkline::limits {

/// Largest output image side [px]. The images drawn with OpenGL (the ID image, id-scale ×
/// the output size, and hatching's tone images) must also fit the GL's largest image side,
/// queried when inkline runs (16384 px with Debian 12's OSMesa).
constexpr int kMaxImageSidePx = 65536;
/// Largest ID-image side the CPU ID rasterizer draws [px]: that of Debian 12's OSMesa, so
/// that --id-raster cpu and gl accept the same scenes (and the rasterizer's 64-bit edge
/// arithmetic has room to spare).
constexpr int kMaxCpuIdImageSidePx = 16384;
/// Smallest field of view [degrees]: narrower, the perspective's 1 / tan(fov / 2) no longer
/// keeps the scene's depths apart (use an orthographic camera).
constexpr double kMinFovDeg = 1e-3;
/// Largest id-scale (ID-image resolution ÷ output resolution) [1].
constexpr double kMaxIdScale = 64.0;
/// Largest frame number of an animation, and most frames one run renders.
constexpr int kMaxFrameNumber = 9999999;
/// Most threads --threads asks for [threads].
constexpr int kMaxThreads = 256;
/// Largest --fps [frames per second].
constexpr double kMaxFps = 1000.0;
/// Largest scene file [bytes], and most elements it may hold.
constexpr size_t kMaxSceneFileBytes = size_t(16) << 20;
constexpr size_t kMaxSceneElements = 1000000;
/// Largest style file: a wiggle pattern or a texture profile [bytes].
constexpr size_t kMaxStyleFileBytes = size_t(64) << 20;
/// Longest error message [bytes]: the rest is cut (the file and the problem come first).
constexpr size_t kMaxMessageBytes = 1000;
/// Largest side of a PGM texture profile [px] (docs/styles.md).
constexpr long kMaxTextureSidePx = 65536;
/// Most cells along a side of <mesh procedural="wave"> [cells]: 1024² cells are 2.1 million
/// triangles, re-made every frame in 0.35 s on these machines and 1 GB in memory (the
/// sample's 96² take about a millisecond).
constexpr int kMaxWaveCells = 1024;

// ---------------------------------------------------------------------------------------
// Mesh files (src/scene/read_*.cpp). Each message that one of these stops gives its value.

/// Largest mesh file read [bytes]: 4 GiB holds a binary STL of kMaxMeshFaces triangles
/// (84 + 50 bytes each: 3.4 GB). A larger file is refused before any of it is read.
constexpr uint64_t kMaxMeshFileBytes = uint64_t(1) << 32;
/// Longest line of a text mesh file (OFF, OBJ, ASCII PLY, ASCII STL) [bytes, without the line
/// break]. 1 MiB holds an OBJ face of 50 000 "v/vt/vn" corners; the reader's line buffer
/// never grows past it, whatever the file (one line of 4 GB of NUL bytes included).
constexpr size_t kMaxMeshLineBytes = size_t(1) << 20;
/// Most vertices, and most faces (triangles, after polygons are fanned), of one mesh. 2^26:
/// OpenMesh's handles are int and a triangle mesh has about 3 halfedges per face, so the
/// counts stay far below 2^31, as do the ID image's 32-bit IDs (faces + feature edges); a
/// mesh this large takes about 13 GB in memory (~200 bytes per triangle with OpenMesh).
constexpr size_t kMaxMeshVertices = size_t(1) << 26;
constexpr size_t kMaxMeshFaces = size_t(1) << 26;
/// Most triangles one vertex may be a corner of. OpenMesh's add_face looks for a vertex's
/// edges by walking around it, so a face costs up to the faces already at its corners, and
/// faces that meet only at one vertex cost their count squared (40 000 of them: 29 s). This
/// bound keeps building the mesh linear in its faces: at it, 1 000 000 faces in clusters of
/// 1 000 load in 17 s, against 1 s for 1 000 000 ordinary ones. Real meshes stay far below
/// it (the sample meshes: at most 12; fan-triangulated discs and cone tips: hundreds).
constexpr size_t kMaxFacesPerVertex = 1024;
/// Largest magnitude of a mesh coordinate [the file's units]. Coordinates are kept in
/// single precision, as OpenMesh's readers kept them (so the largest finite one is
/// FLT_MAX = 3.4e38 anyway), and below 1e38 every squared distance between two points
/// (at most 3 (2e38)^2 = 1.2e77) and every product of two of them stays inside double's
/// range (1.8e308): fitting, framing and the normals never overflow.
constexpr double kMaxMeshCoordinate = 1e38;

// ---------------------------------------------------------------------------------------
// inkline diff, reading one SVG drawing (export/svg_diff.h). The reader keeps one stack entry
// per open level and never recurses, so these bound memory and time and name the refusal.

/// Largest SVG file read [bytes]: a 4096² hatched render is about 40 MB, and the text of
/// kMaxSvgPoints vertices fits many times over.
constexpr size_t kMaxSvgFileBytes = size_t(512) << 20;
/// Deepest nesting of elements, levels entered through <use> included. Generated drawings
/// (Cairo, Inkscape, browsers' exports) nest a few dozen levels at most [levels].
constexpr int kMaxSvgNestingDepth = 256;
/// Longest chain of <use> references followed one inside another: deeper is a cycle or a
/// <use> bomb [references].
constexpr int kMaxSvgUseDepth = 32;
/// Most nodes (elements and text) visited while reading one drawing, a node reached again
/// through another <use> counted again: the element budget that stops a <use> bomb (two
/// <use> per level, 31 levels, would be 2^31 paths) before it fills memory. inkline's own
/// drawings have one element per path, tens of thousands at most [nodes].
constexpr long kMaxSvgElements = 1L << 20;
/// Most vertices of one drawing after curves are flattened, about 120 bytes each with the
/// comparison's index: two drawings at the limit take 1 GB and 8 to 13 s to compare [points].
constexpr long kMaxSvgPoints = 1L << 22;
/// Comparing two drawings: most tests (a segment or node of one drawing's tree visited from
/// a point or segment of the other, beyond the few hints per point), kDiffTestsBase plus this
/// many per segment of both drawings, 15 to 35 ns each. Exact precision and recall cost a test
/// per pair of segments within --tol of each other. Measured per segment against a shifted
/// copy: 1 for 10^6 random strokes (47 at --tol 0), 9 for 10^6 zigzags (127 at --tol 0), 0 for
/// 10^5 lines through one point; about 1000, near the limit, for 2·10^5 strokes inside one
/// pixel. The lines through one point at --tol 0 would need 10^5 each (10^10 in all): refused
/// after 8 s [tests per segment].
constexpr long kMaxDiffTestsPerSegment = 1024;
/// ... plus this many for any pair: 4000 segments all within --tol of each other [tests].
constexpr long kDiffTestsBase = 1L << 24;

/// The shortest dash period a style may ask for: a dash is cut at each of its ends, so a
/// period far below a pixel would cut every stroke into millions of pieces.
constexpr double kMinDashPeriodPx = 0.5;  // [output px]

}  // namespace inkline::limits
