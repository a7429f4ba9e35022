#include "stylize/style.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.h"

namespace inkline {

bool Style::needs_resampling() const {
  return taper == TaperMode::Inside || flare != FlareMode::None || wiggle_amplitude_px > 0.0 ||
         wiggle_width > 0.0 || depth_cue > 0.0;
}

const Style& KindStyles::for_kind(EdgeKind k) const {
  if (any(k & EdgeKind::Silhouette)) return silhouette;
  if (any(k & EdgeKind::Border)) return border;
  if (any(k & EdgeKind::Crease)) return crease;
  return silhouette;
}

const Style& StyleOptions::style_for(uint32_t mesh, EdgeKind kind) const {
  const auto it = per_mesh.find(mesh);
  return (it == per_mesh.end() ? styles : it->second).for_kind(kind);
}

const std::vector<std::string>& style_preset_names() {
  static const std::vector<std::string> names = {"ink", "brush", "sketchy", "technical"};
  return names;
}

namespace {

// A dry-brush alpha profile for the brush preset: dense at the start, breaking up towards
// the end (the values of docs/styles/dry-brush.txt).
const std::vector<double> kDryBrushProfile = {1.0,  1.0,  0.95, 0.9, 1.0,  0.85, 0.9, 0.75,
                                              0.85, 0.7,  0.8,  0.6, 0.75, 0.55, 0.6, 0.45};

KindStyles make_preset(const std::string& name) {
  Style s;
  s.name = name;
  KindStyles k;
  if (name == "ink") {
    // Pen and ink: filled outlines, rounded extension hiding the seams between strokes,
    // heavier lines in front and on nearer objects.
    s.mode = StrokeMode::Outline;
    s.width_px = 2.2;
    s.taper = TaperMode::Extend;
    s.taper_length_px = 1.1;  // half the width: a round cap
    s.depth_cue = 0.4;
    s.distance_cue = true;
    k = KindStyles::all(s);
    k.crease.width_px = 1.2;
    k.crease.taper_length_px = 0.6;
  } else if (name == "brush") {
    // Brush: wide, flared, thinning ends, a little width wiggle, faded and textured.
    s.mode = StrokeMode::Outline;
    s.width_px = 4.5;
    s.taper = TaperMode::Inside;
    s.taper_length_px = 10.0;
    s.flare = FlareMode::Symmetric;
    s.wiggle_amplitude_px = 0.4;
    s.wiggle_period_px = 30.0;
    s.wiggle_width = 0.3;
    s.alpha_fade = 0.35;
    s.texture_alpha = kDryBrushProfile;
    s.color = {0.08, 0.06, 0.05, 1.0};
    k = KindStyles::all(s);
    k.crease.width_px = 2.5;
  } else if (name == "sketchy") {
    // Sketch: thin pencil centerlines that wander by up to 1.2 px.
    s.mode = StrokeMode::Centerline;
    s.width_px = 1.0;
    s.wiggle_amplitude_px = 1.2;
    s.wiggle_period_px = 25.0;
    s.color = {0.15, 0.15, 0.15, 0.9};
    k = KindStyles::all(s);
    k.crease.width_px = 0.7;
  } else if (name == "technical") {
    // Technical pen for plotters: constant-width centerlines, thinner creases.
    s.mode = StrokeMode::Centerline;
    s.width_px = 1.2;
    k = KindStyles::all(s);
    k.crease.width_px = 0.6;
  } else {
    std::string known;
    for (const auto& n : style_preset_names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown style preset '" + name + "' (known: " + known + ")");
  }
  return k;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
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
      if (*end != '\0' || !std::isfinite(x))
        throw InputError(path, "'" + tok + "' is not a finite number", no);
      v.push_back(x);
    }
    if (!v.empty()) out.emplace_back(no, std::move(v));
  }
  return out;
}

}  // namespace

KindStyles style_preset(const std::string& name) { return make_preset(name); }

std::vector<glm::dvec2> read_wiggle_pattern(const std::string& path) {
  std::vector<glm::dvec2> out;
  for (const auto& [no, v] : numeric_lines(path, read_all(path))) {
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
  const std::string text = read_all(path);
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
    if (w > 65536 || h > 65536 || maxval > 65535) throw InputError(path, "PGM too large");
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
