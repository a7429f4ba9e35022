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

// The technical preset's line weights, in mm after ISO 128-20's 0.5 mm line group, and
// its hidden lines: narrow, dashed 12 d / 3 d. Widths in mm become px when the frame is
// drawn, at its mm per px.
TEST(style_preset, technical_line_weights_in_mm) {
  const KindStyles t = style_preset("technical");
  EXPECT_EQ(t.silhouette.width_mm, 0.5);
  EXPECT_EQ(t.border.width_mm, 0.35);
  EXPECT_EQ(t.crease.width_mm, 0.35);
  EXPECT_EQ(t.hidden.width_mm, 0.25);
  EXPECT_EQ(t.hidden.mode, StrokeMode::Centerline);
  EXPECT_EQ(t.hidden.name, "technical");
  StyleOptions o;
  o.styles = t;
  o.per_mesh[2] = t;
  const StyleOptions px = styles_in_px(o, 0.25);
  EXPECT_DOUBLE_EQ(px.styles.silhouette.width_px, 2.0);
  EXPECT_DOUBLE_EQ(px.per_mesh.at(2).hidden.width_px, 1.0);
  EXPECT_EQ(px.styles.crease.width_mm, 0.0);
  const HiddenDash iso = hidden_dash(px.styles.hidden, 1.0);
  EXPECT_EQ(iso.dash_px, 12.0);
  EXPECT_EQ(iso.gap_px, 3.0);
  Style dashed;
  dashed.dash_period_px = 10;
  dashed.dash_on = 0.7;
  EXPECT_DOUBLE_EQ(hidden_dash(dashed, 1.0).dash_px, 7.0);
  // Every other preset's hidden line is half its silhouette's width, in its colour.
  for (const auto& name : style_preset_names()) {
    const KindStyles k = style_preset(name);
    EXPECT_DOUBLE_EQ(k.hidden.width_px, k.silhouette.width_px / 2) << name;
    EXPECT_EQ(k.hidden.color.a, k.silhouette.color.a) << name;
  }
}
