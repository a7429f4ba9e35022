#pragma once
// The CPU ID rasterizer's primitives (cpu_id_rasterizer.h), plain data: triangles and lines
// clipped in clip space, set up in image-space window coordinates (x right, y down, pixel
// (i, j) centred at (i + 0.5, j + 0.5)), and drawn into a band of the ID image's rows and
// its 32-bit float depth buffer with GL's rules (docs/performance.md, "ID images without
// OpenGL: the CPU rasterizer").
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace inkline::cpu_raster {

/// A triangle ready to draw: its edge functions in 1/2^kIdSubpixelBits px, exact.
struct Triangle {
  // Edge k covers pixel (i, j) when c[k] + a[k] i + b[k] j >= 0 (the top-left rule is in c).
  int64_t a[3], b[3], c[3];
  double inv_a[3];  // 1 / |a[k]| (0 when a[k] is 0): a first guess at each row's span, made exact
  double z00, dzdx, dzdy;  // window depth with the face offset, at pixel (0, 0)'s centre [1]
  int col0, col1, row0, row1;  // the pixels whose centres its bounding box holds, clamped
  uint32_t id;
};

/// A line ready to draw: window positions snapped like the triangles' [px], depth [1].
struct Line {
  double xa, ya, za, xb, yb, zb;
  int row0, row1;  // rows it may touch, clamped
  uint32_t id;
};

/// The target of a draw: rows [row0, row1) of a width-px image; ids and depth point at row0.
struct Band {
  int width = 0, row0 = 0, row1 = 0;
  uint32_t* ids = nullptr;
  float* depth = nullptr;
};

/// The bit of Vertex::outside for the near plane.
constexpr unsigned kNearPlaneBit = 1u;

/// A mesh vertex seen by the camera: its clip-space position, which clipping planes it is
/// outside of, and (when inside them all) its snapped window position, made once a frame.
struct Vertex {
  glm::dvec4 clip{0.0};
  unsigned outside = 0;  // a bit per plane (near, far, guard band -x, +x, -y, +y)
  int64_t x = 0, y = 0;  // window position [1/2^kIdSubpixelBits px], when outside is 0
  double z = 0.0;        // window depth, when outside is 0
};
Vertex make_vertex(const glm::dvec4& clip, int width, int height);

/// Clips the triangle against near, far and the guard band (only when a corner is outside
/// one) and appends what is left, as a fan of triangles with this id, set up for a width ×
/// height image with the face offset (glPolygonOffset(factor, units) for a float depth
/// buffer). Zero-area triangles (after snapping) and those outside the image add nothing;
/// with cull_back, nor do those whose corners run clockwise in GL's window (back faces).
void setup_triangle(const Vertex& a, const Vertex& b, const Vertex& c, uint32_t id, int width, int height,
                    double factor, double units, std::vector<Triangle>& out, bool cull_back = false);

/// Clips the segment against near, far and the guard band and appends it, if any is left.
void setup_line(glm::dvec4 a, glm::dvec4 b, uint32_t id, int width, int height, std::vector<Line>& out);

/// Draws the triangle's pixels inside the band: depth test less, depth and ID written.
void draw_triangle(const Triangle& t, const Band& band);

/// Draws the line's pixels inside the band (GL's diamond-exit rule, 1 px wide, depth along
/// the major axis): depth test less-or-equal, depth and ID written.
void draw_line(const Line& l, const Band& band);

}  // namespace inkline::cpu_raster
