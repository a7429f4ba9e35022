#pragma once
// Meshes built in code, for tests, benchmarks and scenes (<mesh procedural="…">): their
// outlines are known analytically. All are closed and outward-oriented except the plane and
// the wave surface, open squares whose faces point to +z.
#include "options/wave_options.h"
#include "scene/mesh.h"

namespace inkline {

/// Axis-aligned cube centred at the origin with the given side length (12 triangles).
Mesh make_cube(double side = 1.0);

/// UV sphere centred at the origin: `segments` around the z axis, `rings` from pole to pole.
Mesh make_uv_sphere(double radius = 0.5, int segments = 128, int rings = 64);

/// Torus around the z axis: major radius R (centre of the tube), minor radius r.
Mesh make_torus(double major_radius = 0.35, double minor_radius = 0.15, int segments = 128,
                int tube_segments = 48);

/// Square in the z = 0 plane, centred at the origin, normal +z, `cells` × `cells` quads.
Mesh make_plane(double side = 1.0, int cells = 1);

/// The wave surface of o at time t [s] (scene/wave_surface.h): make_plane(o.size, o.cells)'s
/// vertices and faces, in the same order at every t, lifted to the waves' heights. Quad
/// (i, j) of the grid (column i from −x, row j from −y) is faces 2·(i + j·cells) and the next.
Mesh make_wave(const WaveOptions& o = {}, double t_s = 0.0);

/// Appends src to dst, transformed by (scale, then translate).
void append_mesh(Mesh& dst, const Mesh& src, double scale, const OpenMesh::Vec3d& offset);

}  // namespace inkline
