#pragma once
// Writing a Frame to SVG, PDF or PNG. Files are written under a temporary name in the
// target folder and renamed when complete, so a failed write leaves no partial file and
// never replaces what was there.
#include <string>

#include "core/frame.h"

namespace inkline {

enum class FileFormat { Svg, Pdf, Png };

/// The format named by a path's extension (.svg, .pdf, .png; case-insensitive).
/// Throws InputError for any other extension.
FileFormat format_of(const std::string& path);

/// Replaces each run of '#' in pattern by the frame number, zero-padded to the run's length
/// ("t-####.svg", 7 -> "t-0007.svg").
std::string expand_pattern(const std::string& pattern, int frame_number);

/// The bytes write_frame writes to path: the frame in the format of path's extension. For
/// writing several files together (core/temp_file.h, OutputFiles).
std::string frame_file_bytes(const Frame& frame, const std::string& path);

/// Writes the frame in the format of path's extension. Creates missing parent folders.
/// Throws InputError when the folder cannot be made or written, InternalError when Cairo
/// fails otherwise.
void write_frame(const Frame& frame, const std::string& path);

}  // namespace inkline
