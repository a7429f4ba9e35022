// Layers are found by kind and kept in drawing order by kind: hatching under the lines.
#include "core/frame.h"

#include <gtest/gtest.h>

using namespace inkline;

TEST(frame, layers_are_ordered_and_found_by_kind) {
  Frame f;
  EXPECT_EQ(f.find(LayerKind::Lines), nullptr);
  f.add_layer(make_layer(LayerKind::Lines, "lines"));
  f.add_layer(make_layer(LayerKind::Hatching, "hatching"));
  f.add_layer(make_layer(LayerKind::Lines, "more lines"));
  ASSERT_EQ(f.layers.size(), 3u);
  EXPECT_EQ(f.layers[0].name, "hatching");
  EXPECT_EQ(f.layers[1].name, "lines");
  EXPECT_EQ(f.layers[2].name, "more lines");  // equal kinds keep the order added
  ASSERT_NE(f.find(LayerKind::Hatching), nullptr);
  EXPECT_EQ(f.find(LayerKind::Hatching)->name, "hatching");
  EXPECT_EQ(f.find(LayerKind::Lines)->name, "lines");
  EXPECT_EQ(f.find(LayerKind::Lines)->mesh, Layer::kAllMeshes);
  EXPECT_EQ(f.find(LayerKind::Lines)->edges, EdgeKind::All);
}

namespace {
Stroke line(EdgeKind kind, uint32_t mesh, double x) {
  Stroke s;
  s.points = {{x, 0.0}, {x, 1.0}};
  s.kind = kind;
  s.mesh = mesh;
  return s;
}
}  // namespace

TEST(frame, lines_split_into_a_layer_per_mesh_and_kind_creases_first) {
  Layer lines = make_layer(LayerKind::Lines, "lines");
  lines.strokes = {line(EdgeKind::Silhouette, 1, 0), line(EdgeKind::Crease, 0, 1), line(EdgeKind::Border, 1, 2),
                   line(EdgeKind::Silhouette | EdgeKind::Crease, 0, 3), line(EdgeKind::Crease, 0, 4),
                   line(EdgeKind::None, 0, 5)};
  const std::vector<Layer> split = split_lines(lines, 2);
  std::vector<std::string> names;
  for (const Layer& l : split) names.push_back(l.name);
  EXPECT_EQ(names, (std::vector<std::string>{"mesh 1 crease", "mesh 2 border", "mesh 1 silhouette", "mesh 2 silhouette"}));
  ASSERT_EQ(split[0].strokes.size(), 2u);  // in their order
  EXPECT_EQ(split[0].strokes[0].points[0].x, 1.0);
  EXPECT_EQ(split[0].strokes[1].points[0].x, 4.0);
  EXPECT_EQ(split[0].edges, EdgeKind::Crease);
  EXPECT_EQ(split[0].mesh, 0u);
  ASSERT_EQ(split[2].strokes.size(), 2u);  // a line of several kinds goes with its primary kind, none with the outline
  EXPECT_EQ(split[2].strokes[0].points[0].x, 3.0);
  EXPECT_EQ(split[2].strokes[1].points[0].x, 5.0);
  // One mesh: the layers are named after the kind alone.
  lines.strokes = {line(EdgeKind::Silhouette, 0, 0), line(EdgeKind::Crease, 0, 1)};
  const std::vector<Layer> one = split_lines(lines, 1);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[0].name, "crease");
  EXPECT_EQ(one[1].name, "silhouette");
  EXPECT_TRUE(split_lines(make_layer(LayerKind::Lines, "lines"), 1).empty());
  Frame f;
  for (const Layer& l : split) f.add_layer(l);
  EXPECT_EQ(f.strokes(LayerKind::Lines).size(), 6u);
}

TEST(frame, a_layer_of_several_meshes_splits_by_mesh) {
  Layer hidden = make_layer(LayerKind::Hidden, "hidden");
  hidden.strokes = {line(EdgeKind::Crease, 2, 0), line(EdgeKind::Silhouette, 0, 1), line(EdgeKind::Border, 2, 2)};
  const std::vector<Layer> split = split_meshes(hidden, "hidden", 3);
  ASSERT_EQ(split.size(), 2u);  // mesh 2 has none
  EXPECT_EQ(split[0].name, "mesh 1 hidden");
  EXPECT_EQ(split[1].name, "mesh 3 hidden");
  EXPECT_EQ(split[1].strokes.size(), 2u);
  EXPECT_EQ(split[1].kind, LayerKind::Hidden);
  const std::vector<Layer> one = split_meshes(hidden, "hidden", 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].name, "hidden");
  EXPECT_EQ(one[0].strokes.size(), 3u);
}
