#pragma once
#include <string>

#include "scene/scene.h"

namespace inkline {

/// Reads a scene XML file (format: docs/scene-format.md). Mesh paths are resolved against
/// the scene file's folder. Throws InputError naming the file, line and attribute for
/// unknown elements or attributes, bad values, or an unreadable file.
Scene load_scene(const std::string& path);

/// Reads a scene from its text, as load_scene reads the file at path (whose name the
/// messages give and against whose folder the mesh and style paths are resolved). The text
/// gets the file's checks: its size, element count and characters.
Scene parse_scene(const std::string& path, std::string text);

/// Whether a path names a scene file (by extension: .xml or .scene).
bool is_scene_file(const std::string& path);

}  // namespace inkline
