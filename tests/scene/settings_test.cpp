// The settings table is the one definition of each setting: its rows are unique, every
// default reads back through its own parser, other values too, and ranges hold at their
// ends. (That the scene file and the command line agree: tests/cli/options_test.cpp.)
#include "scene/settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "support/settings_values.h"

using namespace inkline;
using test::other_value;
using test::try_set;

namespace {

std::string exact(double v) {  // every digit: format_number rounds to 6
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <class T>
void check_table(const std::vector<Setting<T>>& table) {
  std::set<std::string> names;
  for (const Setting<T>& s : table) {
    SCOPED_TRACE(s.name());
    EXPECT_TRUE(names.insert(s.name()).second) << "defined twice";
    EXPECT_FALSE(s.help.empty());
    EXPECT_NE(s.help.back(), '.') << "help is a phrase without the final stop";
    if (s.custom) continue;
    ASSERT_TRUE(s.set && s.show);
    // Its default, shown, reads back as itself (a command-line switch has no default to show).
    const std::string d = s.show(T{});
    if (!d.empty()) {
      T t;
      EXPECT_EQ(try_set(s, t, d), "");
      EXPECT_EQ(s.show(t), d);
    }
    // Another value reads back as itself too (an output file adds to the list it shows).
    const std::string v = other_value(s);
    T t;
    EXPECT_EQ(try_set(s, t, v), "") << v;
    if (s.name() != "file.pattern" && !s.element.empty()) {
      EXPECT_EQ(s.show(t), v);
    }
    // Ranges hold at their ends; NaN is never a number.
    if (s.type == SettingType::Number && std::isfinite(s.range.lo)) {
      T a;
      EXPECT_EQ(try_set(s, a, exact(s.range.lo)).empty(), !s.range.lo_open);
      EXPECT_NE(try_set(s, a, exact(s.range.lo - 1.0)), "");
    }
    if (s.type == SettingType::Number && std::isfinite(s.range.hi)) {
      T a;
      EXPECT_EQ(try_set(s, a, exact(s.range.hi)).empty(), !s.range.hi_open);
      EXPECT_NE(try_set(s, a, exact(s.range.hi + 1.0)), "");
    }
    if (s.type == SettingType::Number || s.type == SettingType::Whole) {
      T a;
      EXPECT_NE(try_set(s, a, "nan").find("is not a finite number"), std::string::npos);
    }
  }
}

}  // namespace

TEST(settings, tables_are_unique_and_read_their_own_values) {
  check_table(scene_settings());
  check_table(mesh_settings());
  check_table(wave_settings());
  check_table(style_choice_settings());
  check_table(style_settings());
  std::set<std::string> flags;
  for (const Setting<Scene>& s : scene_settings()) {
    if (!s.flag.empty()) {
      EXPECT_TRUE(flags.insert(s.flag).second) << s.flag;
    }
  }
  ASSERT_NE(find_flag("--link-angle"), nullptr);
  EXPECT_EQ(find_flag("--link-angle")->name(), "link.angle");
  EXPECT_EQ(find_flag("--no-such-flag"), nullptr);
}

TEST(settings, range_words_and_intervals) {
  EXPECT_EQ((Range{0, 180}).words(), "from 0 to 180");
  EXPECT_EQ((Range{0, 180, true, true}).words(), "between 0 and 180 (exclusive)");
  EXPECT_EQ((Range{0, 100, true, false}).words(), "greater than 0 and at most 100");
  EXPECT_EQ((Range{1}).words(), "at least 1");
  EXPECT_EQ((Range{0, 180, true, true}).interval(), "(0, 180)");
  EXPECT_EQ((Range{0, 100, true, false}).interval(), "(0, 100]");
  EXPECT_EQ((Range{1}).interval(), "≥ 1");
  EXPECT_EQ((Range{0, std::numeric_limits<double>::infinity(), true}).interval(), "> 0");
  EXPECT_EQ(Range{}.interval(), "");
  EXPECT_TRUE((Range{0, 1, true, false}).contains(1.0));
  EXPECT_FALSE((Range{0, 1, true, false}).contains(0.0));
}

// The docs' tables are made from the rows: every element has some, in the docs' format.
TEST(settings, element_rows_make_markdown_tables) {
  for (const std::string& e : documented_elements()) {
    SCOPED_TRACE(e);
    const std::vector<SettingRow> rows = element_rows(e);
    EXPECT_FALSE(rows.empty());
    const std::string md = markdown_table(rows);
    EXPECT_EQ(md.rfind("| attribute | type | default | meaning |\n|---|---|---|---|\n", 0), 0u);
    EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), long(rows.size()) + 2);
  }
  const std::vector<SettingRow> camera = element_rows("camera");
  const auto fov = std::find_if(camera.begin(), camera.end(), [](const SettingRow& r) { return r.attribute == "`fov`"; });
  ASSERT_NE(fov, camera.end());
  EXPECT_EQ(fov->type, "number in [0.001, 180)");
  EXPECT_EQ(fov->default_text, "`35`");
  EXPECT_EQ(element_rows("mesh").front().attribute, "`file`");  // or procedural: neither is required
  EXPECT_EQ(element_rows("mesh").front().default_text, "—");
  const std::vector<SettingRow> wave = element_rows("wave");  // <mesh procedural="wave">'s own
  ASSERT_FALSE(wave.empty());
  EXPECT_EQ(wave.front().attribute, "`size`");
  EXPECT_EQ(wave.front().meaning.substr(wave.front().meaning.size() - 13), "[world units]");
  EXPECT_THROW(element_rows("no-such-element"), InternalError);
}
