#include "raster/cpu_primitives.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include "core/tolerances.h"

namespace inkline::cpu_raster {
namespace {

constexpr int kPlanes = 6;
constexpr int64_t kOne = int64_t(1) << tol::kIdSubpixelBits;  // one px [subpixel units]
constexpr int64_t kHalf = kOne / 2;
constexpr int kMaxPolygon = 3 + kPlanes;  // a triangle clipped by 6 planes has at most 9 corners
// A triangle whose box is narrower than this many columns is drawn by testing each pixel of
// its box against the three edge functions, stepped by integer adds (exact, as the spans):
// cheaper than finding each row's span when a row holds a few pixels (as most of a detailed
// mesh's triangles at 512² are: armadillo 11.5 → 7.0 ms, triceratops 1.33 → 0.84 ms; 12 to 32
// columns measured alike).
constexpr int kScanAllColumns = 16;

// Signed distances of a clip-space point to the clipping planes (inside when >= 0): near,
// far, then the guard band's x and y sides.
std::array<double, kPlanes> plane_distances(const glm::dvec4& c) {
  const double g = tol::kIdGuardBandNdc * c.w;
  return {c.w + c.z, c.w - c.z, g - c.x, g + c.x, g - c.y, g + c.y};
}

unsigned outcode(const glm::dvec4& c) {
  const std::array<double, kPlanes> d = plane_distances(c);
  unsigned code = 0;
  for (int p = 0; p < kPlanes; ++p)
    if (!(d[p] >= 0.0)) code |= 1u << p;  // NaN counts as outside
  return code;
}

// The point where the segment from inside to outside meets the plane: always computed from
// the inside end, so that the two triangles sharing a clipped edge get the same point.
glm::dvec4 cut(const glm::dvec4& in, double d_in, const glm::dvec4& out, double d_out) {
  const double t = d_in / (d_in - d_out);
  return in + t * (out - in);
}

// Sutherland–Hodgman against every plane in `code`; returns the corner count (0 when gone).
int clip_polygon(std::array<glm::dvec4, kMaxPolygon>& poly, int n, unsigned code) {
  std::array<glm::dvec4, kMaxPolygon> next;
  for (int p = 0; p < kPlanes && n > 0; ++p) {
    if (!(code & (1u << p))) continue;
    int m = 0;
    for (int k = 0; k < n; ++k) {
      const glm::dvec4& a = poly[size_t(k)];
      const glm::dvec4& b = poly[size_t((k + 1) % n)];
      const double da = plane_distances(a)[size_t(p)], db = plane_distances(b)[size_t(p)];
      if (da >= 0.0) next[size_t(m++)] = a;
      if ((da >= 0.0) != (db >= 0.0)) next[size_t(m++)] = da >= 0.0 ? cut(a, da, b, db) : cut(b, db, a, da);
    }
    poly = next;
    n = m;
  }
  return n;
}

struct Window {
  double x, y, z;  // image-space window position [px], depth in [0, 1]
};

bool to_window(const glm::dvec4& c, int width, int height, Window& w) {
  if (!(c.w > 0.0)) return false;
  w.x = (c.x / c.w + 1.0) * 0.5 * width;
  w.y = (1.0 - c.y / c.w) * 0.5 * height;
  w.z = (c.z / c.w + 1.0) * 0.5;
  return std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z);
}

// Round to nearest, halves up (no libm call; deterministic).
int64_t snap(double v) { return int64_t(std::floor(v * double(kOne) + 0.5)); }

int64_t floor_div(int64_t n, int64_t d) {  // d > 0
  const int64_t q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}
int64_t ceil_div(int64_t n, int64_t d) { return -floor_div(-n, d); }  // d > 0

// glPolygonOffset's r for a 32-bit float depth buffer: 2^(e - 23), e the exponent of the
// largest |z| (tol::kFloatDepthMantissaBits).
double float_depth_step(double zmax) {
  if (!(zmax > 0.0)) return std::ldexp(1.0, -126 - tol::kFloatDepthMantissaBits);
  // zmax = f 2^e, f in [1, 2): its IEEE exponent e, read from its bits (frexp's e − 1; no libm
  // call on this per-triangle path), and 2^(e − mantissa bits) built from bits alike.
  const uint64_t bits = std::bit_cast<uint64_t>(zmax);
  const int biased = int((bits >> 52) & 0x7ff);
  const int step = biased - tol::kFloatDepthMantissaBits;  // the biased exponent of the result
  if (biased == 0 || biased == 0x7ff || step <= 0) {  // subnormal, infinite, or a subnormal step
    int e = 0;
    std::frexp(zmax, &e);
    return std::ldexp(1.0, e - 1 - tol::kFloatDepthMantissaBits);
  }
  return std::bit_cast<double>(uint64_t(step) << 52);
}

void setup_snapped(int64_t (&X)[3], int64_t (&Y)[3], double (&z)[3], uint32_t id, int width, int height,
                   double factor, double units, std::vector<Triangle>& out, bool cull_back) {
  int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area2 == 0) return;  // zero area: no pixels (as GL)
  // Image y runs down: counter-clockwise in GL's window (a front face) is area2 < 0 here.
  if (cull_back && area2 > 0) return;
  if (area2 < 0) {         // both facings are drawn: make the corners run one way
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    std::swap(z[1], z[2]);
    area2 = -area2;
  }
  Triangle t;
  const int64_t xmin = std::min({X[0], X[1], X[2]}), xmax = std::max({X[0], X[1], X[2]});
  const int64_t ymin = std::min({Y[0], Y[1], Y[2]}), ymax = std::max({Y[0], Y[1], Y[2]});
  t.col0 = int(std::max<int64_t>(0, ceil_div(xmin - kHalf, kOne)));
  t.col1 = int(std::min<int64_t>(width - 1, floor_div(xmax - kHalf, kOne)));
  t.row0 = int(std::max<int64_t>(0, ceil_div(ymin - kHalf, kOne)));
  t.row1 = int(std::min<int64_t>(height - 1, floor_div(ymax - kHalf, kOne)));
  if (t.col0 > t.col1 || t.row0 > t.row1) return;

  for (int k = 0; k < 3; ++k) {  // edge k runs from corner k to corner k + 1
    const int k1 = (k + 1) % 3;
    const int64_t dx = X[k1] - X[k], dy = Y[k1] - Y[k];
    // Fill rule: a pixel centre exactly on a left edge, or on an edge along the bottom of
    // the picture, is inside, on any other edge outside: GL's top-left rule in its y-up
    // window coordinates, as llvmpipe draws it (tested against it). E = dx (Py - Ya) -
    // dy (Px - Xa) >= 0 inside; image y runs down, so a bottom edge runs towards -x.
    const bool top_left = dy < 0 || (dy == 0 && dx < 0);
    t.a[k] = -dy * kOne;
    t.b[k] = dx * kOne;
    t.c[k] = dx * (kHalf - Y[k]) - dy * (kHalf - X[k]) - (top_left ? 0 : 1);
    // (Only the span search of a wide triangle uses it.)
    t.inv_a[k] = t.a[k] == 0 || t.col1 - t.col0 < kScanAllColumns ? 0.0 : 1.0 / double(t.a[k] < 0 ? -t.a[k] : t.a[k]);
  }

  // Depth: window z is linear in screen space; the plane through the snapped corners.
  const double s = 1.0 / double(kOne);
  const double x0 = double(X[0]) * s, y0 = double(Y[0]) * s;
  const double x1 = double(X[1]) * s - x0, y1 = double(Y[1]) * s - y0;
  const double x2 = double(X[2]) * s - x0, y2 = double(Y[2]) * s - y0;
  const double inv_a2 = 1.0 / (double(area2) * s * s);
  const double z1 = z[1] - z[0], z2 = z[2] - z[0];
  t.dzdx = (z1 * y2 - z2 * y1) * inv_a2;
  t.dzdy = (z2 * x1 - z1 * x2) * inv_a2;
  const double slope = std::max(std::abs(t.dzdx), std::abs(t.dzdy));
  const double zmax = std::max({std::abs(z[0]), std::abs(z[1]), std::abs(z[2])});
  const double offset = factor * slope + units * float_depth_step(zmax);
  t.z00 = z[0] + offset + t.dzdx * (0.5 - x0) + t.dzdy * (0.5 - y0);
  t.id = id;
  out.push_back(t);
}

}  // namespace

Vertex make_vertex(const glm::dvec4& clip, int width, int height) {
  Vertex v;
  v.clip = clip;
  v.outside = outcode(clip);
  Window w;
  if (v.outside == 0 && to_window(clip, width, height, w)) {
    v.x = snap(w.x);
    v.y = snap(w.y);
    v.z = w.z;
  } else {
    v.outside |= v.outside == 0 ? 1u : 0u;  // inside but not drawable (w = 0): clipped, dropped
  }
  return v;
}

void setup_triangle(const Vertex& a, const Vertex& b, const Vertex& c, uint32_t id, int width, int height,
                    double factor, double units, std::vector<Triangle>& out, bool cull_back) {
  if (a.outside & b.outside & c.outside) return;  // wholly outside one plane
  if ((a.outside | b.outside | c.outside) == 0) {
    int64_t X[3] = {a.x, b.x, c.x}, Y[3] = {a.y, b.y, c.y};
    double z[3] = {a.z, b.z, c.z};
    setup_snapped(X, Y, z, id, width, height, factor, units, out, cull_back);
    return;
  }
  std::array<glm::dvec4, kMaxPolygon> poly{a.clip, b.clip, c.clip};
  const int n = clip_polygon(poly, 3, a.outside | b.outside | c.outside);
  if (n < 3) return;
  std::array<Window, kMaxPolygon> w;
  for (int k = 0; k < n; ++k)
    if (!to_window(poly[size_t(k)], width, height, w[size_t(k)])) return;
  for (int k = 1; k + 1 < n; ++k) {  // a fan, in order (GL draws a clipped polygon so)
    const Window* tri[3] = {&w[0], &w[size_t(k)], &w[size_t(k + 1)]};
    int64_t X[3], Y[3];
    double z[3];
    for (int i = 0; i < 3; ++i) {
      X[i] = snap(tri[i]->x);
      Y[i] = snap(tri[i]->y);
      z[i] = tri[i]->z;
    }
    setup_snapped(X, Y, z, id, width, height, factor, units, out, cull_back);
  }
}

void setup_line(glm::dvec4 a, glm::dvec4 b, uint32_t id, int width, int height, std::vector<Line>& out) {
  const std::array<double, kPlanes> da = plane_distances(a), db = plane_distances(b);
  double t0 = 0.0, t1 = 1.0;
  for (int p = 0; p < kPlanes; ++p) {
    const double d0 = da[size_t(p)], d1 = db[size_t(p)];
    if (!(d0 >= 0.0) && !(d1 >= 0.0)) return;
    if (d0 < 0.0) t0 = std::max(t0, d0 / (d0 - d1));
    if (d1 < 0.0) t1 = std::min(t1, d0 / (d0 - d1));
  }
  if (!(t0 <= t1)) return;
  const glm::dvec4 ca = t0 > 0.0 ? a + t0 * (b - a) : a;
  const glm::dvec4 cb = t1 < 1.0 ? a + t1 * (b - a) : b;
  Window wa, wb;
  if (!to_window(ca, width, height, wa) || !to_window(cb, width, height, wb)) return;
  const double s = 1.0 / double(kOne);
  Line l{double(snap(wa.x)) * s, double(snap(wa.y)) * s, wa.z,
         double(snap(wb.x)) * s, double(snap(wb.y)) * s, wb.z, 0, 0, id};
  l.row0 = int(std::max(0.0, std::floor(std::min(l.ya, l.yb) - 0.5)));
  l.row1 = int(std::min(double(height - 1), std::floor(std::max(l.ya, l.yb) + 0.5)));
  if (l.row0 > l.row1) return;
  out.push_back(l);
}

void draw_triangle(const Triangle& t, const Band& band) {
  const int j0 = std::max(t.row0, band.row0), j1 = std::min(t.row1, band.row1 - 1);
  if (t.col1 - t.col0 < kScanAllColumns) {  // narrow: every pixel of the box tested, exactly
    for (int j = j0; j <= j1; ++j) {
      int64_t e0 = t.c[0] + t.b[0] * j + t.a[0] * t.col0;
      int64_t e1 = t.c[1] + t.b[1] * j + t.a[1] * t.col0;
      int64_t e2 = t.c[2] + t.b[2] * j + t.a[2] * t.col0;
      const size_t row = size_t(j - band.row0) * size_t(band.width);
      float* depth = band.depth + row;
      uint32_t* ids = band.ids + row;
      const double zr = t.z00 + t.dzdy * j;
      for (int i = t.col0; i <= t.col1; ++i, e0 += t.a[0], e1 += t.a[1], e2 += t.a[2]) {
        if ((e0 | e1 | e2) < 0) continue;  // outside an edge
        const float z = float(std::clamp(zr + t.dzdx * double(i), 0.0, 1.0));
        if (z < depth[i]) {
          depth[i] = z;
          ids[i] = t.id;
        }
      }
    }
    return;
  }
  for (int j = j0; j <= j1; ++j) {
    int64_t lo = t.col0, hi = t.col1;
    // The columns where edge k's function e + a i is >= 0: a guess in double (no integer
    // division), kept within [lo - 1, hi + 1], then moved to the exact bound.
    for (int k = 0; k < 3 && lo <= hi; ++k) {
      const int64_t e = t.c[k] + t.b[k] * j, a = t.a[k];
      if (a > 0) {  // i >= -e / a
        int64_t x = int64_t(std::clamp(std::ceil(double(-e) * t.inv_a[k]), double(lo - 1), double(hi + 1)));
        while (x > lo && e + a * (x - 1) >= 0) --x;
        while (x <= hi && e + a * x < 0) ++x;
        lo = std::max(lo, x);
      } else if (a < 0) {  // i <= e / -a
        int64_t x = int64_t(std::clamp(std::floor(double(e) * t.inv_a[k]), double(lo - 1), double(hi + 1)));
        while (x < hi && e + a * (x + 1) >= 0) ++x;
        while (x >= lo && e + a * x < 0) --x;
        hi = std::min(hi, x);
      } else if (e < 0) {
        hi = lo - 1;
      }
    }
    if (lo > hi) continue;
    const size_t row = size_t(j - band.row0) * size_t(band.width);
    float* depth = band.depth + row;
    uint32_t* ids = band.ids + row;
    const double zr = t.z00 + t.dzdy * j;
    for (int64_t i = lo; i <= hi; ++i) {
      const float z = float(std::clamp(zr + t.dzdx * double(i), 0.0, 1.0));
      if (z < depth[i]) {
        depth[i] = z;
        ids[i] = t.id;
      }
    }
  }
}

void draw_line(const Line& l, const Band& band) {
  const bool x_major = std::abs(l.xb - l.xa) >= std::abs(l.yb - l.ya);
  // u along the major axis, v along the minor one.
  const double ua = x_major ? l.xa : l.ya, va = x_major ? l.ya : l.xa;
  const double ub = x_major ? l.xb : l.yb, vb = x_major ? l.yb : l.xb;
  if (ua == ub) return;  // a point: its one diamond holds its end, so no pixel (GL)
  const double slope = (vb - va) / (ub - ua);
  const double umin = std::min(ua, ub), umax = std::max(ua, ub);
  // Major-axis pixels whose centre is within half a px of the segment's extent.
  double k0 = std::floor(umin - 0.5), k1 = std::floor(umax + 0.5);
  if (x_major) {
    k0 = std::max(k0, 0.0);
    k1 = std::min(k1, double(band.width - 1));
    if (slope != 0.0) {  // only the columns whose row can fall in the band
      const double u0 = ua + (band.row0 - 1 - va) / slope, u1 = ua + (band.row1 + 1 - va) / slope;
      k0 = std::max(k0, std::floor(std::min(u0, u1)) - 1.0);
      k1 = std::min(k1, std::floor(std::max(u0, u1)) + 1.0);
    }
  } else {
    k0 = std::max(k0, double(band.row0));
    k1 = std::min(k1, double(band.row1 - 1));
  }
  if (!(k0 <= k1)) return;  // (both are now inside the image: the casts are safe)
  const int minor_limit = x_major ? band.row1 : band.width;
  for (int k = int(k0); k <= int(k1); ++k) {
    const double c = k + 0.5;
    const double uc = std::clamp(c, umin, umax);  // the segment's point nearest the centre line
    const double vc = va + (uc - ua) * slope;
    // The minor pixel nearest vc; on a boundary between two, the one GL (llvmpipe) takes:
    // the left column (image x), the lower row of the picture (image y).
    const double m = x_major ? std::floor(vc) : std::ceil(vc) - 1.0;
    // Diamond-exit rule: the pixel whose diamond |u - c| + |v - (m + 0.5)| < 1/2 the segment
    // meets (for |slope| <= 1 the nearest point is on the centre line, or the nearest end;
    // the segment passing between two diamonds' corners takes the one above), unless the
    // segment's end b lies in that diamond.
    const double dv = std::abs(vc - (m + 0.5));
    if (!(std::abs(uc - c) + dv < 0.5 || (uc == c && dv == 0.5))) continue;
    if (std::abs(ub - c) + std::abs(vb - (m + 0.5)) < 0.5) continue;
    if (m < (x_major ? band.row0 : 0) || m >= minor_limit) continue;
    const int i = x_major ? k : int(m), j = x_major ? int(m) : k;
    const double t = (c - ua) / (ub - ua);
    const float z = float(std::clamp(l.za + t * (l.zb - l.za), 0.0, 1.0));
    const size_t p = size_t(j - band.row0) * size_t(band.width) + size_t(i);
    if (z <= band.depth[p]) {
      band.depth[p] = z;
      band.ids[p] = l.id;
    }
  }
}

}  // namespace inkline::cpu_raster
