#pragma once
#include <string>

#include "scene/scene.h"

namespace inkline {

/// Reads a scene XML file (format: docs/scene-format.md). Mesh paths are resolved against
/// the scene file's folder. Throws InputError naming the file, line and attribute for
/// unknown elements or attributes, bad values, or an unreadable file.
Scene load_scene(const std::string& path);

/// Whether a path names a scene file (by extension: .xml or .scene).
bool is_scene_file(const std::string& path);

}  // namespace inkline
