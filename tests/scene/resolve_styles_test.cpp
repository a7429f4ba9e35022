// <style> definitions and per-mesh / per-kind choices in scene files.
#include "scene/resolve_styles.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "scene/load_scene.h"

using namespace inkline;

namespace {

// Each scene in a folder of its own: the tests of this file run at once under ctest -j, and
// one rewriting the style files another is reading made it fail now and then.
std::string scene_file(const std::string& name, const std::string& body) {
  const auto dir = std::filesystem::temp_directory_path() / ("inkline-scene-styles-test-" + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "wiggle.txt") << "0 0\n1 0.5\n-1 -0.5\n";
  std::ofstream(dir / "alpha.txt") << "1 0.5 0\n";
  const auto path = dir / name;
  std::ofstream(path) << "<inkline version=\"1\">\n<mesh file=\"a.off\"/>\n<mesh file=\"b.off\" "
                         "style=\"wob\"/>\n"
                      << body << "</inkline>\n";
  return path.string();
}

}  // namespace

TEST(resolve_styles, definitions_and_choices) {
  const Scene s = load_scene(scene_file("s.xml",
      "<style name=\"pen\" preset=\"ink\" width=\"3\" depth-cue=\"0.2\" color=\"1,0,0\"/>\n"
      "<style name=\"wob\" mode=\"centerline\" wiggle-amplitude=\"1.5\" wiggle-file=\"wiggle.txt\" "
      "texture=\"alpha.txt\" flare=\"symmetric\" taper=\"inside\"/>\n"
      "<lines style=\"pen\" crease-style=\"technical\"/>\n"));
  ASSERT_EQ(s.styles.size(), 2u);
  const Style& pen = s.styles.at("pen").silhouette;
  EXPECT_EQ(pen.mode, StrokeMode::Outline);
  EXPECT_DOUBLE_EQ(pen.width_px, 3.0);
  EXPECT_DOUBLE_EQ(pen.depth_cue, 0.2);
  EXPECT_EQ(pen.taper, TaperMode::Extend);  // from the preset
  EXPECT_DOUBLE_EQ(pen.color.r, 1.0);
  const Style& wob = s.styles.at("wob").border;
  EXPECT_EQ(wob.wiggle_pattern.size(), 3u);
  EXPECT_EQ(wob.texture_alpha, (std::vector<double>{1, 0.5, 0}));
  EXPECT_EQ(wob.flare, FlareMode::Symmetric);

  const StyleOptions o = resolve_styles(s);
  EXPECT_TRUE(o.enabled);
  EXPECT_EQ(o.style_for(0, EdgeKind::Silhouette).name, "pen");
  EXPECT_EQ(o.style_for(0, EdgeKind::Crease).name, "technical");
  EXPECT_EQ(o.style_for(1, EdgeKind::Silhouette).name, "wob");
}

TEST(resolve_styles, errors_name_the_problem) {
  EXPECT_THROW(load_scene(scene_file("e1.xml", "<style name=\"wob\" mode=\"dots\"/>\n")), InputError);
  EXPECT_THROW(load_scene(scene_file("e2.xml", "<style name=\"wob\" depth-cue=\"2\"/>\n")), InputError);
  EXPECT_THROW(load_scene(scene_file("e3.xml", "<style name=\"wob\" preset=\"oil\"/>\n")), InputError);
  EXPECT_THROW(load_scene(scene_file("e4.xml", "<style name=\"wob\" shade=\"1\"/>\n")), InputError);
  // mesh b names "wob", which is not defined here.
  EXPECT_THROW(resolve_styles(load_scene(scene_file("e5.xml", ""))), InputError);
}

// hidden-style chooses the hidden lines' style (a preset's hidden line, or a <style> as
// written) without turning the visible lines' styles on; a width in px replaces a preset's
// width in mm.
TEST(resolve_styles, hidden_style) {
  const Scene s = load_scene(scene_file("h.xml",
      "<style name=\"wob\" width=\"0.4\"/>\n"
      "<style name=\"tech2\" preset=\"technical\" width=\"2\"/>\n"
      "<lines hidden=\"true\" hidden-style=\"technical\"/>\n"));
  EXPECT_TRUE(s.frame.detect.hidden);
  EXPECT_EQ(s.styles.at("tech2").silhouette.width_mm, 0.0);
  EXPECT_EQ(s.styles.at("tech2").silhouette.width_px, 2.0);
  const StyleOptions o = resolve_styles(s);
  EXPECT_EQ(o.hidden_for(0).width_mm, 0.25);
  EXPECT_EQ(o.hidden_for(1).name, "wob");  // mesh b's style="wob": its hidden line too
  EXPECT_EQ(o.hidden_for(1).width_px, 0.4);
}

TEST(resolve_styles, hidden_style_alone_keeps_plain_lines) {
  Scene s;
  s.meshes.resize(1);
  s.line_styles.hidden = "technical";
  const StyleOptions o = resolve_styles(s);
  EXPECT_FALSE(o.enabled);
  EXPECT_EQ(o.hidden_for(0).width_mm, 0.25);
}
