#pragma once
// The files a <style> names (docs/styles.md, "Files"): wiggle patterns and texture profiles,
// read into the Style when the scene is read.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "options/style.h"

namespace inkline {

/// Reads a wiggle pattern file: one "d w" pair per line (or just "d"), '#' comments and
/// blank lines ignored, |d|, |w| <= 1, at least 2 pairs. Throws InputError naming the file
/// and line.
std::vector<glm::dvec2> read_wiggle_pattern(const std::string& path);

/// Reads an alpha profile: a text file of numbers in [0, 1] (one or more per line, '#'
/// comments), or a PGM image (P2 or P5) whose column means / maxval give the profile
/// left to right. Throws InputError naming the file.
std::vector<double> read_texture_profile(const std::string& path);

/// Loads wiggle_file and texture_file (when named and not loaded yet) into the style.
void load_style_files(Style& s);

}  // namespace inkline
