#pragma once
// The command line: what to do, and the options that override the scene.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/edge_kind.h"

namespace inkline {

struct RenderArgs {
  std::string input;  // scene file or mesh file; empty = the default sample scene
  std::optional<glm::dvec3> eye, target, up;
  std::optional<double> fov_deg, crease_angle_deg, id_scale;
  std::optional<int> width, height;
  std::optional<EdgeKind> lines;
  bool fit = false;
  std::vector<std::string> outputs;  // -o patterns; replace the scene's when given
  std::string stats_path;            // --stats FILE.json
  std::string visibility;            // --visibility id|exact; empty = id (the default)
  std::string style;                 // --style ink|brush|sketchy|technical; empty = the scene's
  bool clean_outlines = false;       // --clean-outlines: simple outline polygons (CGAL)
  bool color_paths = false;          // --color-paths: each linked path in its own colour
  bool quiet = false;
  // Linking (docs/pipeline.md, "Overlap correction and linking"); unset = the scene's, or LinkOptions' defaults.
  std::optional<std::string> linking;  // --linking hybrid|naive
  std::optional<double> link_angle_deg, link_gap_px, merge_angle_deg, smooth_px, absorb_px;
  // Hatching (docs/pipeline.md "Hatching"); unset = HatchOptions' defaults.
  bool hatch = false;                  // --hatch
  std::optional<double> hatch_density, hatch_min_length_px, hatch_tolerance, hatch_wiggle_px;
  std::optional<int> hatch_steps;      // --hatch-steps N
  std::optional<glm::dvec3> light;     // --light X,Y,Z: direction towards the light
};

struct CliCommand {
  enum class Kind { Render, Help, RenderHelp, Version } kind = Kind::Render;
  RenderArgs render;
};

/// A whole string as a finite number; throws InputError("option 'OPT': …") otherwise.
double parse_number(const std::string& opt, const std::string& text);

/// Parses argv. Throws InputError("option '--fov': …") for unknown options or bad values.
CliCommand parse_command_line(int argc, char** argv);

extern const char* const kMainHelp;
extern const char* const kRenderHelp;

}  // namespace inkline
