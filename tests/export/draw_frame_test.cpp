// draw_frame keeps each layer's name and kind and says which of the drawn paths are its:
// what a writer needs to group the drawing by layer.
#include "export/draw_frame.h"

#include <gtest/gtest.h>

#include <pugixml.hpp>

#include "export/write_frame.h"
#include "support/scenes.h"

using namespace inkline;

namespace {

Stroke line(double y) {
  Stroke s;
  s.points = {{1.0, y}, {30.0, y}};
  return s;
}

Frame two_layer_frame() {
  Frame f;
  f.width = f.height = 40;
  f.add_layer(make_layer(LayerKind::Lines, "lines", {line(5), line(10), line(15)}));
  Stroke dot;  // one point: not drawn
  dot.points = {{3.0, 3.0}};
  f.add_layer(make_layer(LayerKind::Hatching, "hatching", {line(20), dot, line(25)}));
  return f;
}

}  // namespace

TEST(draw_frame, returns_each_layer_with_its_name_and_paths) {
  const Frame f = two_layer_frame();
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, f.width, f.height);
  cairo_t* cr = cairo_create(s);
  const std::vector<DrawnLayer> drawn = draw_frame(cr, f);
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  ASSERT_EQ(drawn.size(), 2u);
  EXPECT_EQ(drawn[0].name, "hatching");  // under the lines
  EXPECT_EQ(drawn[0].kind, LayerKind::Hatching);
  EXPECT_EQ(drawn[0].first_path, 0u);
  EXPECT_EQ(drawn[0].paths, 2u);
  EXPECT_EQ(drawn[1].name, "lines");
  EXPECT_EQ(drawn[1].kind, LayerKind::Lines);
  EXPECT_EQ(drawn[1].first_path, 2u);
  EXPECT_EQ(drawn[1].paths, 3u);
}

TEST(draw_frame, paths_counted_are_the_svg_paths_in_order) {
  const std::string dir = test::fresh_dir("draw-frame");
  write_frame(two_layer_frame(), dir + "/f.svg");
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file((dir + "/f.svg").c_str()));
  std::vector<std::string> d;
  for (const pugi::xpath_node& n : doc.select_nodes("//path[@d]")) d.push_back(n.node().attribute("d").value());
  ASSERT_EQ(d.size(), 5u);
  EXPECT_NE(d[0].find("M 1 20"), std::string::npos) << d[0];  // the hatching first
  EXPECT_NE(d[2].find("M 1 5"), std::string::npos) << d[2];   // then the lines
}
