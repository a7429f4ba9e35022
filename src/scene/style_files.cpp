#include "scene/style_files.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "core/input_file.h"
#include "core/limits.h"

namespace inkline {
namespace {

std::string read_all(const std::string& path, const char* what) {
  return read_input_file(path, limits::kMaxStyleFileBytes, what);
}

// Numbers of each line, '#' starting a comment.
std::vector<std::pair<int, std::vector<double>>> numeric_lines(const std::string& path,
                                                               const std::string& text) {
  std::vector<std::pair<int, std::vector<double>>> out;
  std::istringstream in(text);
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    std::vector<double> v;
    std::string tok;
    while (ls >> tok) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (*end != '\0' || !std::isfinite(x))  // (the file's text is not echoed)
        throw InputError(path, "value " + std::to_string(v.size() + 1) + " is not a finite number", no);
      v.push_back(x);
    }
    if (!v.empty()) out.emplace_back(no, std::move(v));
  }
  return out;
}

}  // namespace

std::vector<glm::dvec2> read_wiggle_pattern(const std::string& path) {
  std::vector<glm::dvec2> out;
  for (const auto& [no, v] : numeric_lines(path, read_all(path, "wiggle file"))) {
    if (v.size() > 2) throw InputError(path, "expected 'd' or 'd w' on a line", no);
    const glm::dvec2 p(v[0], v.size() > 1 ? v[1] : 0.0);
    if (std::abs(p.x) > 1.0 || std::abs(p.y) > 1.0)
      throw InputError(path, "offsets must be between -1 and 1", no);
    out.push_back(p);
  }
  if (out.size() < 2) throw InputError(path, "a wiggle pattern needs at least 2 lines of offsets");
  return out;
}

std::vector<double> read_texture_profile(const std::string& path) {
  const std::string text = read_all(path, "texture file");
  std::vector<double> out;
  if (text.size() >= 2 && text[0] == 'P' && (text[1] == '2' || text[1] == '5')) {
    // PGM: header "P2|P5 width height maxval" (with '#' comments), then the samples.
    std::istringstream in(text.substr(2));
    auto next = [&](const char* what) {
      std::string tok;
      while (in >> tok) {
        if (tok[0] == '#') {
          std::string rest;
          std::getline(in, rest);
          continue;
        }
        char* end = nullptr;
        const long v = std::strtol(tok.c_str(), &end, 10);
        if (*end != '\0' || v <= 0) break;
        return v;
      }
      throw InputError(path, std::string("PGM header: bad or missing ") + what);
    };
    const long w = next("width"), h = next("height"), maxval = next("maxval");
    if (w > limits::kMaxTextureSidePx || h > limits::kMaxTextureSidePx || maxval > 65535)
      throw InputError(path, "PGM too large");
    std::vector<double> sum(size_t(w), 0.0);
    if (text[1] == '2') {
      for (long j = 0; j < h; ++j)
        for (long i = 0; i < w; ++i) {
          long v = -1;
          if (!(in >> v) || v < 0 || v > maxval) throw InputError(path, "PGM: missing or bad sample");
          sum[size_t(i)] += double(v);
        }
    } else {
      in.get();  // the single whitespace after maxval
      const int bytes = maxval > 255 ? 2 : 1;
      for (long j = 0; j < h; ++j)
        for (long i = 0; i < w; ++i) {
          int v = 0;
          for (int b = 0; b < bytes; ++b) {
            const int c = in.get();
            if (c == EOF) throw InputError(path, "PGM: the image data ends early");
            v = v * 256 + c;
          }
          sum[size_t(i)] += double(std::min<long>(v, maxval));
        }
    }
    for (double s : sum) out.push_back(s / double(h) / double(maxval));
    return out;
  }
  for (const auto& [no, v] : numeric_lines(path, text))
    for (double a : v) {
      if (a < 0.0 || a > 1.0) throw InputError(path, "alpha values must be from 0 to 1", no);
      out.push_back(a);
    }
  if (out.empty()) throw InputError(path, "an alpha profile needs at least one value");
  return out;
}

void load_style_files(Style& s) {
  if (!s.wiggle_file.empty() && s.wiggle_pattern.empty()) s.wiggle_pattern = read_wiggle_pattern(s.wiggle_file);
  if (!s.texture_file.empty() && s.texture_alpha.empty()) s.texture_alpha = read_texture_profile(s.texture_file);
}

}  // namespace inkline
