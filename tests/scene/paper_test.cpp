// Paper sizes, lengths and scales as the settings read them.
#include "scene/paper.h"
#include "scene/parse_text.h"

#include <gtest/gtest.h>

using namespace inkline;

TEST(paper, named_sizes_and_custom_ones) {
  EXPECT_EQ(parse_paper("A4")->width_mm, 210.0);
  EXPECT_EQ(parse_paper("a4")->height_mm, 297.0);
  EXPECT_EQ(parse_paper("A3")->height_mm, 420.0);
  EXPECT_EQ(parse_paper(" A5 ")->width_mm, 148.0);
  EXPECT_TRUE(parse_paper("letter")->inches);
  EXPECT_DOUBLE_EQ(parse_paper("Letter")->width_mm, 215.9);
  EXPECT_DOUBLE_EQ(parse_paper("tabloid")->height_mm, 431.8);
  const auto custom = parse_paper("120x80mm");
  ASSERT_TRUE(custom);
  EXPECT_EQ(custom->width_mm, 120.0);
  EXPECT_EQ(custom->height_mm, 80.0);
  EXPECT_FALSE(custom->inches);
  EXPECT_DOUBLE_EQ(parse_paper("4x6in")->height_mm, 152.4);
  EXPECT_TRUE(parse_paper("4x6IN")->inches);
  for (const char* bad : {"", "B5", "A4x", "x10mm", "10x0mm", "0x10mm", "-1x10mm", "10x10", "10x10cm", "nanxnanmm",
                          "infx1mm", "1e400x1mm"})
    EXPECT_FALSE(parse_paper(bad)) << bad;
}

TEST(paper, lengths_in_their_units) {
  EXPECT_EQ(*parse_length_mm("10mm"), 10.0);
  EXPECT_EQ(*parse_length_mm("10"), 10.0);
  EXPECT_EQ(*parse_length_mm("1.5cm"), 15.0);
  EXPECT_DOUBLE_EQ(*parse_length_mm("0.5in"), 12.7);
  EXPECT_DOUBLE_EQ(*parse_length_mm("72pt"), 25.4);
  EXPECT_EQ(*parse_length_mm("0"), 0.0);
  for (const char* bad : {"", "-1mm", "mm", "1km", "1 mm x", "nan", "inf"}) EXPECT_FALSE(parse_length_mm(bad)) << bad;
}

TEST(paper, model_units_and_scales) {
  EXPECT_EQ(*parse_unit_mm("mm"), 1.0);
  EXPECT_EQ(*parse_unit_mm("m"), 1000.0);
  EXPECT_DOUBLE_EQ(*parse_unit_mm("ft"), 304.8);
  EXPECT_FALSE(parse_unit_mm("yd"));
  EXPECT_EQ(*parse_scale("1:2"), 0.5);
  EXPECT_EQ(*parse_scale("2:1"), 2.0);
  EXPECT_EQ(*parse_scale("0.25"), 0.25);
  for (const char* bad : {"", "0", "1:0", "0:1", "-1:2", "1:", ":2", "a:b", "1:2:3", "1e-320:1e300"})
    EXPECT_FALSE(parse_scale(bad)) << bad;
  EXPECT_EQ(scale_text(0.5), "1:2");
  EXPECT_EQ(scale_text(2.0), "2:1");
  EXPECT_EQ(scale_text(1.0), "1:1");
  EXPECT_EQ(scale_text(0.3), "0.3");
}

TEST(paper, titles_are_plain_utf8_text) {
  EXPECT_TRUE(is_plain_text("Fan disk, part 3 — Ø 12 mm <rev. A> & co"));
  EXPECT_TRUE(is_plain_text("tab\there\nand a line"));
  EXPECT_TRUE(is_plain_text("\xf0\x9f\x93\x90"));  // U+1F4D0
  for (const char* bad : {"\xff", "a\xc3", "\xc0\xaf", "\xe0\x80\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "bell\x07",
                          "del\x7f", "\xc2\x85"})
    EXPECT_FALSE(is_plain_text(bad)) << bad;
}
