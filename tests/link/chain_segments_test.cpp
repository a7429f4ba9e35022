#include "link/chain_segments.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"
#include "link/link_checks.h"

using namespace inkline;
using namespace inkline::test;

namespace {

// Geometry whose edge i runs from vertex ends[i].first to ends[i].second, all in mesh 0.
MeshGeometry edges(const std::vector<std::pair<uint32_t, uint32_t>>& ends) {
  MeshGeometry g;
  for (auto [v0, v1] : ends) {
    MeshEdge e;
    e.v0 = v0, e.v1 = v1;
    g.edges.push_back(e);
  }
  g.edge_mesh.assign(ends.size(), 0);
  return g;
}

// Every point of every path is an end of some segment, bit for bit.
bool only_segment_ends(const std::vector<Path>& paths, const std::vector<Segment>& segs) {
  for (const Path& p : paths)
    for (glm::dvec2 x : p.points) {
      bool found = false;
      for (const Segment& s : segs) found = found || x == s.a || x == s.b;
      if (!found) return false;
    }
  return true;
}

glm::dvec2 at_angle(glm::dvec2 from, double deg, double len) {
  return from + len * glm::dvec2(std::cos(radians(deg)), std::sin(radians(deg)));
}

}  // namespace

// A square's four sides, scrambled and given in both directions, meeting at its four
// vertices: one closed path through the corners (two ends meet at each, so the curve goes on
// whatever the angle), with the corners exactly where the segments put them.
TEST(chain_segments, square_is_one_closed_path_through_its_corners) {
  const MeshGeometry g = edges({{0, 1}, {2, 1}, {3, 0}, {2, 3}});
  const std::vector<Segment> segs = {segment({10, 10}, {20, 10}, 0), segment({20, 20}, {20, 10}, 1),
                                     segment({10, 20}, {10, 10}, 2), segment({20, 20}, {10, 20}, 3)};
  const auto paths = chain_segments(segs, g);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_TRUE(paths[0].closed);
  EXPECT_EQ(paths[0].points.size(), 4u);
  EXPECT_TRUE(only_segment_ends(paths, segs));
}

// Where three ends meet, the two that continue most smoothly (below θmax) are joined and the
// third ends its path there, wherever it comes in the input.
TEST(chain_segments, three_ends_at_a_vertex_join_the_smoothest_pair) {
  const glm::dvec2 v(50, 50);
  const MeshGeometry g = edges({{0, 1}, {1, 2}, {1, 3}});
  const Segment in = segment({0, 50}, v, 0);                         // arrives heading +x
  const Segment straight = segment(v, at_angle(v, 10, 30), 1);       // turns 10°
  const Segment sharp = segment(v, at_angle(v, 80, 30), 2);          // turns 80°
  for (const auto& segs : {std::vector<Segment>{in, straight, sharp}, std::vector<Segment>{sharp, in, straight}}) {
    const auto paths = chain_segments(segs, g);
    ASSERT_EQ(paths.size(), 2u);
    size_t longest = paths[0].points.size() >= paths[1].points.size() ? 0 : 1;
    EXPECT_EQ(paths[longest].points.size(), 3u);  // in -> straight
    EXPECT_EQ(paths[1 - longest].points.size(), 2u);
    EXPECT_TRUE(only_segment_ends(paths, segs));
  }
  // All three at θmax or more from each other: nothing joins.
  const Segment up = segment(v, at_angle(v, 120, 30), 1), down = segment(v, at_angle(v, -120, 30), 2);
  EXPECT_EQ(chain_segments({in, up, down}, g).size(), 3u);
  // A smaller θmax than the 10° turn leaves the smooth pair apart too.
  EXPECT_EQ(chain_segments({in, straight, sharp}, g, 5.0).size(), 3u);
}

// Ends that are not at a vertex (a visible run stopped by an occluder, or clipped) join only
// with an end at the very same point; a near miss stays two paths, and no end moves.
TEST(chain_segments, ends_off_vertices_join_only_at_the_same_point) {
  const MeshGeometry g = edges({{0, 1}, {2, 3}});
  Segment a = segment({0, 0}, {10, 0}, 0), b = segment({10, 0}, {20, 1}, 1);
  a.tb = 0.5, b.ta = 0.25;  // neither end at its edge's vertex
  EXPECT_EQ(chain_segments({a, b}, g).size(), 1u);
  Segment c = b;
  c.a = {10.0, 1e-9};
  const auto apart = chain_segments({a, c}, g);
  EXPECT_EQ(apart.size(), 2u);
  EXPECT_TRUE(only_segment_ends(apart, {a, c}));
  // The same vertex index joins ends even when their points differ by rounding.
  Segment d = segment({0, 0}, {10, 0}, 0), e = segment({10.0 + 1e-12, 0}, {20, 1}, 1);
  const auto at_vertex = chain_segments({d, e}, edges({{0, 1}, {1, 2}}));
  ASSERT_EQ(at_vertex.size(), 1u);
  EXPECT_TRUE(only_segment_ends(at_vertex, {d, e}));
}

// Segments of different scene meshes never join, even at one point.
TEST(chain_segments, meshes_stay_apart) {
  MeshGeometry g = edges({{0, 1}, {1, 2}});
  g.edge_mesh = {0, 1};
  EXPECT_EQ(chain_segments({segment({0, 0}, {10, 0}, 0), segment({10, 0}, {20, 0}, 1)}, g).size(), 2u);
}
