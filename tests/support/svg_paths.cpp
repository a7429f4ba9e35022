#include "support/svg_paths.h"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

#include <pugixml.hpp>

namespace inkline::test {
namespace {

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
      const std::vector<double> n = svg_numbers(token);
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

}  // namespace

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

std::vector<double> svg_numbers(const std::string& text) {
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

std::vector<SvgPath> svg_paths(const std::string& svg_file) {
  pugi::xml_document doc;
  if (!doc.load_file(svg_file.c_str())) throw std::runtime_error("cannot read SVG " + svg_file);
  std::vector<SvgPath> out;
  for (pugi::xpath_node xn : doc.select_nodes("//*[local-name()='path']")) {
    const pugi::xml_node n = xn.node();
    out.push_back({subpaths(n.attribute("d").as_string()), n.attribute("style").as_string(), in_hatching(n)});
  }
  return out;
}

}  // namespace inkline::test
