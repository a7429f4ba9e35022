#include "support/dash_crawl.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <pugixml.hpp>

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace inkline::test {
namespace {

// The value of one property in an SVG style attribute ("" when absent).
std::string style_value(const std::string& style, const std::string& name) {
  size_t at = 0;
  while ((at = style.find(name + ":", at)) != std::string::npos) {
    if (at == 0 || style[at - 1] == ';' || style[at - 1] == ' ') {
      const size_t from = at + name.size() + 1, to = style.find(';', from);
      return style.substr(from, to == std::string::npos ? std::string::npos : to - from);
    }
    at += name.size();
  }
  return {};
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  const char* p = text.c_str();
  char* end = nullptr;
  while (*p) {
    if (std::isdigit(static_cast<unsigned char>(*p)) || *p == '-' || *p == '+' || *p == '.') {
      out.push_back(std::strtod(p, &end));
      if (end == p) break;
      p = end;
    } else {
      ++p;
    }
  }
  return out;
}

// The subpaths of a path's d as polylines: absolute M, L, C (flattened) and Z, as Cairo
// writes them.
std::vector<std::vector<glm::dvec2>> subpaths(const std::string& d) {
  std::vector<std::vector<glm::dvec2>> out;
  char cmd = 0;
  std::vector<double> args;
  auto flush = [&] {
    if (cmd == 'M') {
      for (size_t i = 0; i + 1 < args.size(); i += 2) {
        if (i == 0) out.emplace_back();
        out.back().push_back({args[i], args[i + 1]});
      }
    } else if (cmd == 'L' && !out.empty()) {
      for (size_t i = 0; i + 1 < args.size(); i += 2) out.back().push_back({args[i], args[i + 1]});
    } else if (cmd == 'C' && !out.empty()) {
      for (size_t i = 0; i + 5 < args.size(); i += 6) {
        const glm::dvec2 p0 = out.back().back(), c0(args[i], args[i + 1]), c1(args[i + 2], args[i + 3]),
                         p1(args[i + 4], args[i + 5]);
        for (int k = 1; k <= 32; ++k) {
          const double t = k / 32.0, u = 1.0 - t;
          out.back().push_back(u * u * u * p0 + 3.0 * u * u * t * c0 + 3.0 * u * t * t * c1 + t * t * t * p1);
        }
      }
    } else if (cmd == 'Z' && !out.empty() && !out.back().empty()) {
      out.back().push_back(out.back().front());
    }
    args.clear();
  };
  std::string token;
  for (size_t i = 0; i <= d.size(); ++i) {
    const char c = i < d.size() ? d[i] : 'E';
    if (std::isalpha(static_cast<unsigned char>(c)) && c != 'e') {
      const std::vector<double> n = numbers(token);
      args.insert(args.end(), n.begin(), n.end());
      flush();
      cmd = c;
      token.clear();
    } else {
      token += c;
    }
  }
  return out;
}

bool in_hatching(pugi::xml_node n) {
  for (pugi::xml_node a = n.parent(); a; a = a.parent())
    if (std::string(a.attribute("id").as_string()).find("hatching") != std::string::npos) return true;
  return false;
}

glm::dvec2 point_at(const std::vector<glm::dvec2>& line, const std::vector<double>& s, double at) {
  size_t i = 1;
  while (i + 1 < line.size() && s[i] < at) ++i;
  const double len = s[i] - s[i - 1];
  const double t = len > 0.0 ? std::clamp((at - s[i - 1]) / len, 0.0, 1.0) : 0.0;
  return line[i - 1] + (line[i] - line[i - 1]) * t;
}

// f(centre, length) for every drawn dash. A path with a dash array holds one dash per "on"
// interval of its pattern (started stroke-dashoffset into it); a dash counts, at the centre
// of its interval, when that centre lies on the path (a dash cut by the path's end is
// counted where its pattern puts it). A path without one is itself a dash, centred at half
// its length.
template <class F>
void each_dash(const std::string& file, F f) {
  pugi::xml_document doc;
  if (!doc.load_file(file.c_str())) throw std::runtime_error("cannot read SVG " + file);
  for (pugi::xpath_node xn : doc.select_nodes("//*[local-name()='path']")) {
    const pugi::xml_node n = xn.node();
    if (in_hatching(n)) continue;
    const std::string style = n.attribute("style").as_string();
    const std::vector<double> dash = numbers(style_value(style, "stroke-dasharray"));
    const std::vector<double> offset = numbers(style_value(style, "stroke-dashoffset"));
    for (const auto& line : subpaths(n.attribute("d").as_string())) {
      if (line.size() < 2) continue;
      std::vector<double> s{0.0};
      for (size_t i = 1; i < line.size(); ++i) s.push_back(s.back() + glm::length(line[i] - line[i - 1]));
      const double length = s.back();
      if (dash.empty()) {
        f(point_at(line, s, length * 0.5), length);
        continue;
      }
      double period = 0.0;
      for (double v : dash) period += v;
      if (!(period > 0.0)) continue;
      const double o = offset.empty() ? 0.0 : offset[0];
      // Pattern position x is at arc length x − o; every period from before the start.
      for (double base = std::floor(o / period) * period - period; base - o <= length; base += period) {
        double at = base;
        for (size_t j = 0; j < dash.size(); at += dash[j], ++j) {
          if (j % 2 == 1) continue;  // the gaps
          const double c = at + dash[j] * 0.5 - o;
          if (c >= 0.0 && c <= length) f(point_at(line, s, c), dash[j]);
        }
      }
    }
  }
}

}  // namespace

std::vector<glm::dvec2> dash_centres(const std::string& svg_file) {
  std::vector<glm::dvec2> out;
  each_dash(svg_file, [&](glm::dvec2 c, double) { out.push_back(c); });
  return out;
}

std::vector<double> dash_lengths(const std::string& svg_file) {
  std::vector<double> out;
  each_dash(svg_file, [&](glm::dvec2, double len) { out.push_back(len); });
  return out;
}

double jumped_share(const std::vector<glm::dvec2>& before, const std::vector<glm::dvec2>& next,
                    double radius_px) {
  if (next.empty()) return 0.0;
  // A grid of cells radius_px wide: a centre's near ones are in its cell's 3 × 3.
  const double cell = std::max(radius_px, 1e-9);
  std::map<std::pair<long, long>, std::vector<glm::dvec2>> grid;
  auto key = [&](glm::dvec2 p) { return std::make_pair(long(std::floor(p.x / cell)), long(std::floor(p.y / cell))); };
  for (glm::dvec2 p : before) grid[key(p)].push_back(p);
  size_t jumped = 0;
  for (glm::dvec2 p : next) {
    const auto [cx, cy] = key(p);
    bool near = false;
    for (long dx = -1; dx <= 1 && !near; ++dx)
      for (long dy = -1; dy <= 1 && !near; ++dy) {
        auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end()) continue;
        for (glm::dvec2 q : it->second)
          if (glm::length(p - q) <= radius_px) { near = true; break; }
      }
    jumped += !near;
  }
  return double(jumped) / double(next.size());
}

}  // namespace inkline::test
