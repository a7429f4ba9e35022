#include "export/write_frame.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "core/errors.h"
#include "core/temp_file.h"
#include "export/encode_frame.h"

namespace fs = std::filesystem;

namespace inkline {

FileFormat format_of(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".svg") return FileFormat::Svg;
  if (ext == ".pdf") return FileFormat::Pdf;
  if (ext == ".png") return FileFormat::Png;
  throw InputError(path, "unknown output format " + quote(ext) + " (use .svg, .pdf or .png)");
}

std::string expand_pattern(const std::string& pattern, int frame_number) {
  std::string out;
  for (size_t i = 0; i < pattern.size();) {
    if (pattern[i] != '#') {
      out += pattern[i++];
      continue;
    }
    size_t run = 0;
    while (i + run < pattern.size() && pattern[i + run] == '#') ++run;
    std::string num = std::to_string(frame_number);
    if (num.size() < run) num.insert(0, run - num.size(), '0');
    out += num;
    i += run;
  }
  return out;
}

std::string frame_file_bytes(const Frame& frame, const std::string& path) {
  return encode_frame(frame, format_of(path), path);
}

void write_frame(const Frame& frame, const std::string& path) {
  write_text_file(path, frame_file_bytes(frame, path));
}

}  // namespace inkline
