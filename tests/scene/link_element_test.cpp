// The scene file's <link> element (docs/scene-format.md) sets FrameOptions::link.
#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.h"
#include "scene/load_scene.h"
#include "support/scenes.h"

using namespace inkline;

namespace {

std::string write_scene(const std::string& dir, const std::string& link) {
  const std::string path = dir + "/s.xml";
  std::ofstream(path) << "<inkline version=\"1\">\n  <mesh file=\"m.off\"/>\n  " << link << "\n</inkline>\n";
  std::ofstream(dir + "/m.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  return path;
}

}  // namespace

TEST(link_element, attributes_set_the_options) {
  const std::string dir = test::fresh_dir("scene-link");
  const Scene s = load_scene(write_scene(dir, "<link mode=\"naive\" angle=\"30\" gap=\"1.5\" merge-angle=\"2\" absorb=\"0\" smooth=\"0.5\"/>"));
  EXPECT_EQ(s.frame.link.mode, LinkMode::Naive);
  EXPECT_EQ(s.frame.link.max_angle_deg, 30.0);
  EXPECT_EQ(s.frame.link.max_gap_px, 1.5);
  EXPECT_EQ(s.frame.link.merge_angle_deg, 2.0);
  EXPECT_EQ(s.frame.link.smooth_px, 0.5);
  EXPECT_EQ(s.frame.link.absorb_px, 0.0);
  const Scene d = load_scene(write_scene(dir, ""));
  EXPECT_EQ(d.frame.link.mode, LinkMode::Hybrid);
  EXPECT_EQ(d.frame.link.max_angle_deg, 45.0);
  EXPECT_EQ(d.frame.link.max_gap_px, 2.0);
  EXPECT_EQ(d.frame.link.merge_angle_deg, 1.0);
  EXPECT_EQ(d.frame.link.smooth_px, 0.0);
  EXPECT_EQ(d.frame.link.absorb_px, 1.0);
}

TEST(link_element, bad_values_name_the_attribute) {
  const std::string dir = test::fresh_dir("scene-link-bad");
  for (const char* bad : {"<link mode=\"fancy\"/>", "<link angle=\"200\"/>", "<link gap=\"-1\"/>", "<link absorb=\"-0.5\"/>",
                          "<link colour=\"red\"/>"}) {
    try {
      load_scene(write_scene(dir, bad));
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("s.xml:3"), std::string::npos) << e.what();
    }
  }
}
