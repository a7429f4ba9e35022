// The command line and the scene file are two spellings of one settings table: the same
// value through either sets the same field, a bad value gets the same words, and --help
// lists every flag with the table's default and range.
#include "cli/options.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "core/errors.h"
#include "scene/load_scene.h"
#include "support/scenes.h"
#include "support/settings_values.h"

using namespace inkline;

namespace {

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

CliCommand parse(std::vector<std::string> args) {
  args.insert(args.begin(), "inkline");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return parse_command_line(int(argv.size()), argv.data());
}

std::string scene_with(const std::string& dir, const Setting<Scene>& s, const std::string& value) {
  return write(dir + "/s.xml", "<inkline>\n<mesh file=\"m.off\"/>\n<" + s.element + " " + s.attribute +
                                   "=\"" + value + "\"/>\n</inkline>\n");
}

}  // namespace

TEST(options, scene_file_and_command_line_set_the_same_field) {
  const std::string dir = test::fresh_dir("options-agree");
  write(dir + "/m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  int both = 0;
  for (const Setting<Scene>& s : scene_settings()) {
    if (s.custom || s.element.empty() || s.flag.empty()) continue;
    SCOPED_TRACE(s.name());
    ++both;
    const std::string v = test::other_value(s);
    const Scene from_file = load_scene(scene_with(dir, s, v));
    std::vector<std::string> args = {"render", dir + "/m.off", s.flag};
    if (s.type != SettingType::Bool) args.push_back(v);
    Scene from_flags;
    from_flags.source = dir + "/m.off";
    apply_settings(parse(args).render, from_flags);
    EXPECT_EQ(s.show(from_file), v);
    EXPECT_EQ(s.show(from_flags), v);
  }
  EXPECT_GE(both, 20);
}

TEST(options, a_bad_value_gets_the_same_words_from_both) {
  const std::string dir = test::fresh_dir("options-bad");
  write(dir + "/m.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  for (const Setting<Scene>& s : scene_settings()) {
    // (A switch has no bad value, and a title's, a control character or broken UTF-8, is tested
    // apart: tests/cli/print_test.cpp.)
    if (s.custom || s.element.empty() || s.flag.empty() || s.type == SettingType::Bool ||
        s.type == SettingType::Words)
      continue;
    SCOPED_TRACE(s.name());
    const bool numeric = s.type == SettingType::Number || s.type == SettingType::Whole;
    const std::string bad = s.type == SettingType::Size ? "0x0" : numeric ? "1e9" : "???";
    std::string file_error, flag_error;
    try {
      load_scene(scene_with(dir, s, bad));
    } catch (const InputError& e) {
      file_error = e.what();
    }
    try {
      parse({"render", "m.off", s.flag, bad});
    } catch (const InputError& e) {
      flag_error = e.what();
    }
    const std::string file_prefix = "attribute '" + s.attribute + "' of <" + s.element + ">: ";
    const std::string flag_prefix = "option '" + s.flag + "': ";
    ASSERT_NE(file_error.find(file_prefix), std::string::npos) << file_error;
    ASSERT_EQ(flag_error.rfind(flag_prefix, 0), 0u) << flag_error;
    EXPECT_EQ(file_error.substr(file_error.find(file_prefix) + file_prefix.size()),
              flag_error.substr(flag_prefix.size()));
  }
}

// --help shows every flag of the table, with its default and range as the table has them,
// and names no flag the table does not have (besides the command line's own).
TEST(options, help_agrees_with_the_settings_table) {
  const std::string help = render_help();
  const Scene defaults;
  std::set<std::string> table_flags = {"-o", "--output", "--stats", "-q", "--quiet", "--threads", "--help"};
  for (const Setting<Scene>& s : scene_settings()) {
    if (s.flag.empty()) continue;
    SCOPED_TRACE(s.flag);
    table_flags.insert(s.flag);
    EXPECT_NE(std::find(help_groups().begin(), help_groups().end(), s.group), help_groups().end());
    const size_t at = help.find("  " + s.flag + " ");
    ASSERT_NE(at, std::string::npos) << help;
    // The flag's entry: up to the next line that starts a flag.
    const size_t end = help.find("\n  -", at + 1);
    const std::string entry = help.substr(at, end == std::string::npos ? std::string::npos : end - at);
    std::string flat;  // wrapped lines joined
    for (char c : entry) flat += c == '\n' ? ' ' : c;
    flat = std::regex_replace(flat, std::regex(" +"), " ");
    const std::string d = s.show(defaults);
    if (s.type != SettingType::Bool && !d.empty()) {
      EXPECT_NE(flat.find("default " + d), std::string::npos) << flat;
    }
    if ((s.type == SettingType::Number || s.type == SettingType::Whole) && !s.range.interval().empty()) {
      EXPECT_NE(flat.find(s.range.interval()), std::string::npos) << flat;
    }
  }
  const std::regex flag(R"((^|[\s(])(--?[a-z][a-z-]*))");
  for (auto it = std::sregex_iterator(help.begin(), help.end(), flag); it != std::sregex_iterator(); ++it)
    EXPECT_TRUE(table_flags.count((*it)[2].str())) << (*it)[2].str() << " is not in the table";
}

TEST(options, outputs_replace_the_scenes_and_default_to_inkline_out) {
  Scene s;
  s.source = "dir/cow.off";
  apply_settings(parse({"render", "dir/cow.off"}).render, s);
  EXPECT_EQ(s.output.patterns(), (std::vector<std::string>{"inkline-out/cow.svg", "inkline-out/cow.pdf",
                                                            "inkline-out/cow.png"}));
  Scene t;
  t.source = "scene.xml";
  t.output.name = "x";
  t.output.files = {"f.svg"};
  apply_settings(parse({"render", "scene.xml", "-o", "a.png", "-o", "b.svg"}).render, t);
  EXPECT_EQ(t.output.patterns(), (std::vector<std::string>{"a.png", "b.svg"}));
}

TEST(options, eye_and_target_and_up_are_checked_together) {
  Scene s;
  EXPECT_THROW(apply_settings(parse({"render", "m.off", "--eye", "1,1,1", "--target", "1,1,1"}).render, s), InputError);
  Scene t;
  EXPECT_THROW(apply_settings(parse({"render", "m.off", "--eye", "0,0,5", "--up", "0,0,1"}).render, t), InputError);
  Scene huge;  // finite, but the view's arithmetic overflows: named by the flags given
  huge.source = "m.off";
  try {
    apply_settings(parse({"render", "m.off", "--eye", "1e200,1e200,1e200", "--up", "1,0,0"}).render, huge);
    ADD_FAILURE() << "a camera 1e200 from its target was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "camera option '--eye', '--up': the eye and the target are too far apart "
                                     "(the view's arithmetic overflows)");
  }
  for (const char* bad : {"1e-320", "0x10", "0.0009"})
    EXPECT_THROW(parse({"render", "m.off", "--fov", bad}), InputError) << bad;
  for (const char* bad : {"1,2,3,", "1,2", "1,2,3,4", ",1,2", "1;2;3"})
    EXPECT_THROW(parse({"render", "m.off", "--eye", bad}), InputError) << bad;
  for (const char* bad : {"4294967297x4294967297", "65537x1", "0x512", "512x", "x512", "1e3x1e3", "512x512x1"})
    EXPECT_THROW(parse({"render", "m.off", "--size", bad}), InputError) << bad;
  Scene v;
  apply_settings(parse({"render", "m.off", "--eye", "0,-5,0"}).render, v);
  EXPECT_TRUE(v.camera_given);  // the camera as given: no automatic framing
  Scene w;
  apply_settings(parse({"render", "m.off", "--fov", "20"}).render, w);
  EXPECT_FALSE(w.camera_given);  // framed automatically, at the fov given
}
