// The style presets: one list of names, each known, modes as docs/styles.md gives them.
#include "options/style.h"

#include <gtest/gtest.h>

#include "core/errors.h"

using namespace inkline;

TEST(style_preset, every_name_is_known_and_modes_as_documented) {
  for (const auto& name : style_preset_names()) EXPECT_EQ(style_preset(name).silhouette.name, name);
  EXPECT_EQ(style_preset("ink").silhouette.mode, StrokeMode::Outline);
  EXPECT_EQ(style_preset("brush").silhouette.mode, StrokeMode::Outline);
  EXPECT_EQ(style_preset("sketchy").silhouette.mode, StrokeMode::Centerline);
  EXPECT_EQ(style_preset("technical").silhouette.mode, StrokeMode::Centerline);
  EXPECT_LT(style_preset("ink").crease.width_px, style_preset("ink").silhouette.width_px);
  EXPECT_THROW(style_preset("charcoal"), InputError);
  // The periodic presets (Bourdev): dashes of period 16 px half on, the sine wave.
  EXPECT_EQ(style_preset("dashed").silhouette.dash_period_px, 16.0);
  EXPECT_EQ(style_preset("dashed").silhouette.dash_on, 0.5);
  EXPECT_EQ(style_preset("dashed").silhouette.pattern_period_px(), 16.0);
  EXPECT_EQ(style_preset("sine").silhouette.pattern_period_px(), style_preset("sine").silhouette.wiggle_period_px);
  EXPECT_EQ(style_preset("technical").silhouette.pattern_period_px(), 0.0);
  EXPECT_GT(style_preset("sketchy").silhouette.pattern_period_px(), 0.0);  // its wiggle
}

TEST(style_preset, the_list_names_every_preset) {
  EXPECT_EQ(style_preset_names(),
            (std::vector<std::string>{"ink", "brush", "sketchy", "technical", "dashed", "sine"}));
  EXPECT_EQ(style_preset_list(), "ink, brush, sketchy, technical, dashed, sine");
}
