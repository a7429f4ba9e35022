#include "export/write_frame.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "support/scenes.h"

using namespace inkline;
namespace fs = std::filesystem;

TEST(write_frame, expand_pattern_pads_each_run_of_hashes) {
  EXPECT_EQ(expand_pattern("t-####.svg", 7), "t-0007.svg");
  EXPECT_EQ(expand_pattern("t-#.svg", 12), "t-12.svg");
  EXPECT_EQ(expand_pattern("a##/b###.png", 5), "a05/b005.png");
  EXPECT_EQ(expand_pattern("plain.svg", 3), "plain.svg");
}

TEST(write_frame, format_from_extension) {
  EXPECT_EQ(format_of("a/b.svg"), FileFormat::Svg);
  EXPECT_EQ(format_of("B.PDF"), FileFormat::Pdf);
  EXPECT_EQ(format_of("c.png"), FileFormat::Png);
  EXPECT_THROW(format_of("d.jpg"), InputError);
  EXPECT_THROW(format_of("noext"), InputError);
}

namespace {
Frame one_line_frame() {
  Frame f;
  f.width = 40;
  f.height = 20;
  Stroke s;
  s.points = {{1.0, 2.0}, {30.5, 15.25}};
  f.add_layer(make_layer(LayerKind::Lines, "lines", {s}));
  return f;
}
}  // namespace

// SVG user units are image-space pixels: width/height in px and a matching viewBox; the
// stroke's coordinates appear as given; no temporary file is left behind.
TEST(write_frame, svg_is_in_pixels_and_leaves_no_temporary) {
  const std::string dir = inkline::test::fresh_dir("write-svg");
  write_frame(one_line_frame(), dir + "/sub/f.svg");
  const std::string svg = inkline::test::slurp(dir + "/sub/f.svg");
  EXPECT_NE(svg.find("width=\"40px\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("height=\"20px\""), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\"0 0 40 20\""), std::string::npos);
  EXPECT_NE(svg.find("M 1 2 L 30.5 15.25"), std::string::npos) << svg;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir + "/sub"), fs::directory_iterator{}), 1);
}

TEST(write_frame, pdf_and_png_are_byte_identical_across_writes) {
  const std::string dir = inkline::test::fresh_dir("write-det");
  for (const char* ext : {".pdf", ".png", ".svg"}) {
    write_frame(one_line_frame(), dir + "/a" + ext);
    write_frame(one_line_frame(), dir + "/b" + ext);
    EXPECT_EQ(inkline::test::slurp(dir + "/a" + ext), inkline::test::slurp(dir + "/b" + ext)) << ext;
  }
}
