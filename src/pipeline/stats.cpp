#include "pipeline/stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace inkline {
namespace {

double find(const std::vector<std::pair<std::string, double>>& kv, const std::string& key,
            double fallback) {
  for (const auto& [k, v] : kv)
    if (k == key) return v;
  return fallback;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  if (v == std::floor(v) && std::fabs(v) < 1e15) std::snprintf(buf, sizeof buf, "%.0f", v);
  else std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

// Writes kv as a JSON object; keys sharing a prefix before a dot nest, at the place of the
// prefix's first key.
std::string object(const std::vector<std::pair<std::string, double>>& kv) {
  std::vector<std::string> parts, prefixes;
  for (size_t i = 0; i < kv.size(); ++i) {
    const std::string& key = kv[i].first;
    const size_t dot = key.find('.');
    if (dot == std::string::npos) {
      parts.push_back("\"" + key + "\": " + number(kv[i].second));
      continue;
    }
    const std::string prefix = key.substr(0, dot + 1);
    if (std::find(prefixes.begin(), prefixes.end(), prefix) != prefixes.end()) continue;
    prefixes.push_back(prefix);
    std::vector<std::pair<std::string, double>> inner;
    for (size_t j = i; j < kv.size(); ++j)
      if (kv[j].first.compare(0, prefix.size(), prefix) == 0)
        inner.emplace_back(kv[j].first.substr(prefix.size()), kv[j].second);
    parts.push_back("\"" + key.substr(0, dot) + "\": " + object(inner));
  }
  std::string out = "{";
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? ", " : "") + parts[i];
  return out + "}";
}

}  // namespace

double FrameStats::get_ms(const std::string& key, double fallback) const {
  return find(ms, key, fallback);
}
double FrameStats::get_count(const std::string& key, double fallback) const {
  return find(counts, key, fallback);
}

std::string stats_json(const std::vector<FrameStats>& frames, const SequenceStats* sequence) {
  std::string out = "{\"frames\": [";
  for (size_t i = 0; i < frames.size(); ++i) {
    if (i) out += ",";
    out += "\n  {\"frame\": " + std::to_string(frames[i].frame) + ", \"ms\": " +
           object(frames[i].ms) + ", \"counts\": " + object(frames[i].counts) + "}";
  }
  out += "\n]";
  if (sequence) {
    const SequenceStats& s = *sequence;
    const double render_ms = s.frames_ms - s.writing_ms;
    out += ",\n\"sequence\": " + object({{"frames", double(s.frames)},
                                          {"total_ms", s.total_ms},
                                          {"load_ms", s.load_ms},
                                          {"gl_setup_ms", s.gl_setup_ms},
                                          {"warmup_frames", double(s.warmup_frames)},
                                          {"warmup_ms", s.warmup_ms},
                                          {"pipelined", s.pipelined ? 1.0 : 0.0},
                                          {"fps", s.frames_ms > 0.0 ? s.frames * 1000.0 / s.frames_ms : 0.0},
                                          {"fps_without_writing", render_ms > 0.0 ? s.frames * 1000.0 / render_ms : 0.0}});
  }
  return out + "}\n";
}

}  // namespace inkline
