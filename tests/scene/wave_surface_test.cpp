// The wave surface of <mesh procedural="wave">: the same topology at every time, only the
// heights moving; deterministic; faces towards +z; Tessendorf's dispersion (longer waves
// travel faster); cheap enough to re-make every frame.
#include "scene/wave_surface.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "core/math.h"
#include "scene/build_geometry.h"
#include "scene/procedural_mesh.h"
#include "support/scenes.h"

using namespace inkline;

namespace {

// The corner indices of every face, in order.
std::vector<std::vector<int>> faces_of(const Mesh& m) {
  std::vector<std::vector<int>> out;
  for (auto fh : m.faces()) {
    std::vector<int> f;
    for (auto vh : m.fv_range(fh)) f.push_back(vh.idx());
    out.push_back(f);
  }
  return out;
}

WaveOptions small_waves() {
  WaveOptions o;
  o.cells = 24;
  return o;
}

}  // namespace

TEST(wave_surface, the_same_topology_at_every_time_only_heights_move) {
  const WaveOptions o = small_waves();
  const Mesh a = make_wave(o, 0.0), b = make_wave(o, 0.7);
  ASSERT_EQ(a.n_vertices(), size_t(25 * 25));
  ASSERT_EQ(a.n_faces(), size_t(2 * 24 * 24));
  EXPECT_EQ(b.n_vertices(), a.n_vertices());
  EXPECT_EQ(faces_of(a), faces_of(b));
  EXPECT_EQ(faces_of(a), faces_of(make_plane(o.size, o.cells)));  // make_plane's faces
  double moved = 0.0;
  for (auto vh : a.vertices()) {
    const Mesh::Point p = a.point(vh), q = b.point(vh);
    EXPECT_EQ(p[0], q[0]);  // x and y stay: a height field
    EXPECT_EQ(p[1], q[1]);
    moved = std::max(moved, std::abs(p[2] - q[2]));
  }
  EXPECT_GT(moved, 0.3 * o.amplitude);  // visibly
  // Quad (i, j) is faces 2·(i + j·cells) and the next (scene/procedural_mesh.h).
  const int i = 5, j = 7, first = 2 * (i + j * o.cells), v00 = i + j * (o.cells + 1);
  EXPECT_EQ(faces_of(a)[size_t(first)], (std::vector<int>{v00, v00 + 1, v00 + o.cells + 2}));
  EXPECT_EQ(faces_of(a)[size_t(first + 1)], (std::vector<int>{v00, v00 + o.cells + 2, v00 + o.cells + 1}));
}

TEST(wave_surface, deterministic_and_seeded) {
  const WaveOptions o = small_waves();
  EXPECT_EQ(wave_positions(o, 0.0), wave_positions(o, 0.0));
  EXPECT_EQ(wave_positions(o, 1.25), wave_positions(o, 1.25));
  const std::vector<glm::dvec3> p = wave_positions(o, 0.0);
  const Mesh m = make_wave(o, 0.0);
  for (auto vh : m.vertices()) {
    const glm::dvec3& v = p[size_t(vh.idx())];
    EXPECT_EQ(m.point(vh), Mesh::Point(v.x, v.y, v.z));
  }
  WaveOptions other = o;
  other.seed = 2;
  EXPECT_NE(wave_positions(other, 0.0), p);
  // The main wave is the seed's alone: the others are drawn after it.
  EXPECT_EQ(wave_set(other)[0].k, wave_set(o)[0].k);
  EXPECT_EQ(wave_set(other)[0].direction, wave_set(o)[0].direction);
  // A flat wave is make_plane exactly.
  WaveOptions flat = o;
  flat.amplitude = 0.0;
  const Mesh plane = make_plane(o.size, o.cells), still = make_wave(flat, 3.0);
  for (auto vh : plane.vertices()) EXPECT_EQ(plane.point(vh), still.point(vh));
}

TEST(wave_surface, faces_point_to_plus_z_at_every_time) {
  WaveOptions o = small_waves();
  for (double amplitude : {0.01, 0.08, 0.3}) {  // flat-ish, the default's double, steep
    o.amplitude = amplitude;
    for (double t : {0.0, 0.4, 2.9}) {
      const MeshGeometry g = test::geometry_of({{make_wave(o, t)}});
      ASSERT_EQ(g.n_faces(), size_t(2 * o.cells * o.cells));  // none degenerate
      double lowest = 1.0;
      for (const glm::dvec3& n : g.face_normals) lowest = std::min(lowest, n.z);
      EXPECT_GT(lowest, 0.0) << amplitude << " at " << t;
      if (amplitude == 0.01) {
        EXPECT_GT(lowest, 0.9);
      }
      // Open square: 4 · cells border edges, every other edge between two faces.
      size_t borders = 0;
      for (const MeshEdge& e : g.edges) borders += e.f1 == MeshEdge::kNoFace;
      EXPECT_EQ(borders, size_t(4 * o.cells));
    }
  }
}

TEST(wave_surface, the_height_stays_within_its_bound) {
  const WaveOptions o = small_waves();
  const double bound = wave_height_bound(o);
  EXPECT_GT(bound, o.amplitude);  // the main wave and some
  double highest = 0.0;
  for (double t = 0.0; t < 3.0; t += 0.1)
    for (const glm::dvec3& p : wave_positions(o, t)) {
      ASSERT_LE(std::abs(p.z), bound + 1e-12);
      highest = std::max(highest, std::abs(p.z));
    }
  EXPECT_GT(highest, 0.5 * bound);
}

// Tessendorf: ω = sqrt(g·k) in deep water, so the phase speed ω / k grows with the length.
TEST(wave_surface, deep_water_dispersion_longer_waves_travel_faster) {
  WaveOptions o;
  o.waves = 6;
  const std::vector<Wave> w = wave_set(o);
  ASSERT_EQ(w.size(), 6u);
  EXPECT_DOUBLE_EQ(w[0].omega, 2.0 * kPi / o.period_s);  // the main wave's period
  EXPECT_DOUBLE_EQ(w[0].k, 2.0 * kPi / o.wavelength);
  const double g = w[0].omega * w[0].omega / w[0].k;
  for (size_t i = 1; i < w.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_NEAR(w[i].omega, std::sqrt(g * w[i].k), 1e-12 * w[i].omega);
    EXPECT_GT(w[i].k, w[0].k);                          // shorter than the main wave
    EXPECT_LT(w[i].omega / w[i].k, w[0].omega / w[0].k);  // and slower
    EXPECT_LT(w[i].amplitude, w[0].amplitude);
    const double off = std::acos(std::clamp(glm::dot(w[i].direction, w[0].direction), -1.0, 1.0));
    EXPECT_LE(degrees(off), o.spread_deg + 1e-9);
  }
}

// One wave along +y: the crest a vertex had at t is at t + Δt one phase speed further on.
TEST(wave_surface, a_single_wave_travels_along_its_direction) {
  WaveOptions o;
  o.waves = 1;
  o.cells = 200;
  o.direction_deg = 90.0;
  const std::vector<glm::dvec3> p = wave_positions(o, 0.0);
  const Wave w = wave_set(o)[0];
  const double c = w.omega / w.k;            // phase speed [world units / s]
  const double cell = o.size / o.cells, dt = 4 * cell / c;  // 4 rows on
  const std::vector<glm::dvec3> q = wave_positions(o, dt);
  const size_t n = size_t(o.cells) + 1;
  for (size_t j = 20; j + 10 < n; j += 17)
    for (size_t i : {size_t(0), size_t(77), n - 1}) {
      EXPECT_NEAR(q[(j + 4) * n + i].z, p[j * n + i].z, 1e-9);
      EXPECT_NEAR(p[j * n + i].z, o.amplitude * std::cos(w.k * p[j * n + i].y), 1e-12);
    }
}

TEST(wave_surface, a_wavelength_too_short_for_the_grid_is_a_problem) {
  WaveOptions o;  // size 2, 96 cells: 5 cells are 0.104 world units
  EXPECT_EQ(wave_problem(o), "");
  o.wavelength = 0.1;
  EXPECT_NE(wave_problem(o).find("must be at least 5 cells (0.104167 world units at size 2 and 96 cells), got 0.1"),
            std::string::npos)
      << wave_problem(o);
  o.cells = 200;
  EXPECT_EQ(wave_problem(o), "");
}

// Re-made every frame: the sample's 96 × 96 grid in well under a millisecond.
TEST(wave_surface, cheap_enough_for_every_frame) {
  const WaveOptions o;  // 96 cells
  double best = 1e9;
  for (int k = 0; k < 20; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<glm::dvec3> p = wave_positions(o, k / 12.0);
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ASSERT_EQ(p.size(), size_t(97 * 97));
  }
  std::cout << "    wave_positions, 96 x 96 cells: " << best << " ms\n";
  EXPECT_LT(best, 5.0);  // about 0.1 ms; loose, for loaded machines
}
