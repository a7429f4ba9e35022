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
