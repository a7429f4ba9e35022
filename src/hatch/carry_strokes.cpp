#include "hatch/carry_strokes.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"

namespace inkline {
namespace {

glm::dvec3 corner(const MeshGeometry& g, long f, int k) { return g.positions[g.faces[size_t(f)][k]]; }

bool share_vertex(const MeshGeometry& g, long a, long b) {
  const glm::uvec3 fa = g.faces[size_t(a)], fb = g.faces[size_t(b)];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (fa[i] == fb[j]) return true;
  return false;
}

}  // namespace

MovedStrokes move_strokes(const std::vector<HatchStroke>& previous, const MeshGeometry& g,
                          const Camera& cam, const DirectionImage& faces) {
  MovedStrokes out;
  out.strokes.reserve(previous.size());
  const glm::dmat4 vp = cam.view_projection();
  for (const HatchStroke& old : previous) {
    if (old.frames_left <= 0) {
      ++out.dropped.lifetime;
      continue;
    }
    if (old.face < 0 || size_t(old.face) >= g.n_faces()) {
      ++out.dropped.off_surface;
      continue;
    }
    const glm::dvec3 p = old.bary.x * corner(g, old.face, 0) + old.bary.y * corner(g, old.face, 1) +
                         old.bary.z * corner(g, old.face, 2);
    const glm::dvec4 c = vp * glm::dvec4(p, 1.0);
    const glm::dvec3 q = c.w > 0.0 ? clip_to_image(c, cam.width, cam.height) : glm::dvec3(-1.0);
    if (!(q.x >= 0.0 && q.y >= 0.0 && q.x < cam.width && q.y < cam.height)) {  // NaN: off too
      ++out.dropped.off_surface;
      continue;
    }
    const long seen = faces.face_at(int(q.x), int(q.y));
    if (seen < 0) {
      ++out.dropped.off_surface;
      continue;
    }
    if (seen != old.face && !share_vertex(g, seen, old.face)) {
      ++out.dropped.hidden;
      continue;
    }
    HatchStroke s = old;
    s.moved_px = glm::length(glm::dvec2(q.x, q.y) - old.centre);
    s.centre = {q.x, q.y};
    ++s.age;
    --s.frames_left;
    out.strokes.push_back(std::move(s));
  }
  return out;
}

void anchor_strokes(std::vector<HatchStroke>& strokes, const MeshGeometry& g, const Camera& cam,
                    const DirectionImage& faces) {
  const glm::dmat4 inv = glm::inverse(cam.view_projection());
  auto unproject = [&](double x, double y, double z) {
    const glm::dvec4 h = inv * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(h) / h.w;
  };
  for (HatchStroke& s : strokes) {
    if (s.face >= 0) continue;
    const long f = faces.face_at(int(std::floor(s.centre.x)), int(std::floor(s.centre.y)));
    if (f < 0 || size_t(f) >= g.n_faces()) continue;
    // The pixel's ray through the centre: from the near plane to the far plane.
    const double nx = 2.0 * s.centre.x / cam.width - 1.0, ny = 1.0 - 2.0 * s.centre.y / cam.height;
    const glm::dvec3 o = unproject(nx, ny, -1.0), d = unproject(nx, ny, 1.0) - o;
    const glm::dvec3 a = corner(g, f, 0), b = corner(g, f, 1), c = corner(g, f, 2);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double den = glm::dot(n, d), nn = glm::dot(n, n);
    glm::dvec3 bary(1.0 / 3.0);
    if (nn > 0.0 && std::abs(den) > 1e-12 * std::sqrt(nn) * glm::length(d)) {
      const glm::dvec3 p = o + d * (glm::dot(n, a - o) / den);
      // Barycentric coordinates: the sub-triangles' signed areas against the face's.
      bary = {glm::dot(n, glm::cross(c - b, p - b)) / nn, glm::dot(n, glm::cross(a - c, p - c)) / nn, 0.0};
      bary.z = 1.0 - bary.x - bary.y;
      bary = glm::max(bary, glm::dvec3(0.0));
      const double sum = bary.x + bary.y + bary.z;
      bary = sum > 0.0 && std::isfinite(sum) ? bary / sum : glm::dvec3(1.0 / 3.0);
    }
    s.face = f;
    s.bary = bary;
  }
}

int stroke_lifetime(uint64_t seed, const HatchOptions& opt) {
  SplitMix64 rng(seed ^ 0x6c69666574696d65ull);  // "lifetime": not the wiggle's numbers
  return opt.min_lifetime + int(std::floor(rng.uniform01() * double(opt.lifetime_spread)));
}

double stroke_fade(int age, int frames_left, int fade_frames) {
  if (fade_frames <= 0) return 1.0;
  const int k = std::min(age, frames_left);
  return k >= fade_frames ? 1.0 : double(k + 1) / double(fade_frames + 1);
}

}  // namespace inkline
