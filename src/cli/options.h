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
  bool quiet = false;
};

struct CliCommand {
  enum class Kind { Render, Help, RenderHelp, Version } kind = Kind::Render;
  RenderArgs render;
};

/// Parses argv. Throws InputError("option '--fov': …") for unknown options or bad values.
CliCommand parse_command_line(int argc, char** argv);

extern const char* const kMainHelp;
extern const char* const kRenderHelp;

}  // namespace inkline
