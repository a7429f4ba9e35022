#include "export/svg_diff.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

#include <pugixml.hpp>

#include "core/errors.h"
#include "core/math.h"
#include "core/tolerances.h"

namespace inkline {
namespace {

using Affine = glm::dmat3;  // 2D affine transform, column-major, acting on (x, y, 1)
using Polylines = std::vector<std::vector<glm::dvec2>>;

glm::dvec2 apply(const Affine& m, glm::dvec2 p) { return glm::dvec2(m * glm::dvec3(p, 1.0)); }

Affine matrix(double a, double b, double c, double d, double e, double f) {
  return Affine(glm::dvec3(a, b, 0), glm::dvec3(c, d, 0), glm::dvec3(e, f, 1));
}

struct Reader {
  std::string source;
  SvgReadOptions opt;
  std::map<std::string, pugi::xml_node> ids;
  SvgGeometry out;
  int use_depth = 0;

  [[noreturn]] void fail(const std::string& what) const { throw InputError(source, what); }

  // Numbers in a list ("1,2 3-4.5.5e1"): strtod does the SVG number grammar.
  std::vector<double> numbers(const char* s) const {
    std::vector<double> v;
    while (*s) {
      while (*s && (std::isspace(uint8_t(*s)) || *s == ',')) ++s;
      if (!*s) break;
      char* end = nullptr;
      const double x = std::strtod(s, &end);
      if (end == s) fail(std::string("bad number in '") + s + "'");
      if (!std::isfinite(x)) fail("non-finite number in the drawing");
      v.push_back(x);
      s = end;
    }
    return v;
  }

  Affine transform_of(pugi::xml_node n) const {
    Affine m(1.0);
    const char* s = n.attribute("transform").value();
    while (*s) {
      while (*s && (std::isspace(uint8_t(*s)) || *s == ',')) ++s;
      if (!*s) break;
      const char* open = std::strchr(s, '(');
      const char* close = open ? std::strchr(open, ')') : nullptr;
      if (!close) fail(std::string("bad transform '") + n.attribute("transform").value() + "'");
      std::string name(s, open);
      while (!name.empty() && std::isspace(uint8_t(name.back()))) name.pop_back();
      const std::vector<double> a = numbers(std::string(open + 1, close).c_str());
      auto need = [&](size_t lo, size_t hi) {
        if (a.size() < lo || a.size() > hi) fail("transform '" + name + "' has the wrong number of values");
      };
      Affine t(1.0);
      if (name == "matrix") {
        need(6, 6);
        t = matrix(a[0], a[1], a[2], a[3], a[4], a[5]);
      } else if (name == "translate") {
        need(1, 2);
        t = matrix(1, 0, 0, 1, a[0], a.size() > 1 ? a[1] : 0.0);
      } else if (name == "scale") {
        need(1, 2);
        t = matrix(a[0], 0, 0, a.size() > 1 ? a[1] : a[0], 0, 0);
      } else if (name == "rotate") {
        if (a.size() != 1 && a.size() != 3) fail("transform 'rotate' has the wrong number of values");
        const double c = std::cos(radians(a[0])), sn = std::sin(radians(a[0]));
        t = matrix(c, sn, -sn, c, 0, 0);
        if (a.size() == 3) t = matrix(1, 0, 0, 1, a[1], a[2]) * t * matrix(1, 0, 0, 1, -a[1], -a[2]);
      } else if (name == "skewX") {
        need(1, 1);
        t = matrix(1, 0, std::tan(radians(a[0])), 1, 0, 0);
      } else if (name == "skewY") {
        need(1, 1);
        t = matrix(1, std::tan(radians(a[0])), 0, 1, 0, 0);
      } else {
        fail("unknown transform '" + name + "'");
      }
      m = m * t;
      s = close + 1;
    }
    return m;
  }

  void add(std::vector<glm::dvec2> line, const Affine& m) {
    if (line.empty()) return;
    for (auto& p : line) {
      p = apply(m, p);
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail("non-finite coordinate in the drawing");
    }
    out.points += line.size();
    out.polylines.push_back(std::move(line));
  }

  // Flattens a cubic Bézier by recursive subdivision until flat within the tolerance.
  void cubic(std::vector<glm::dvec2>& line, glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 p2,
             glm::dvec2 p3, int depth = 0) {
    const glm::dvec2 d = p3 - p0;
    const double len = glm::length(d);
    auto dist = [&](glm::dvec2 p) {
      return len > 0 ? std::abs(d.x * (p.y - p0.y) - d.y * (p.x - p0.x)) / len : glm::length(p - p0);
    };
    if (depth >= tol::kDiffMaxFlattenDepth || std::max(dist(p1), dist(p2)) <= opt.flatten_tol_px) {
      line.push_back(p3);
      return;
    }
    const glm::dvec2 a = (p0 + p1) * 0.5, b = (p1 + p2) * 0.5, c = (p2 + p3) * 0.5;
    const glm::dvec2 ab = (a + b) * 0.5, bc = (b + c) * 0.5, m = (ab + bc) * 0.5;
    cubic(line, p0, a, ab, m, depth + 1);
    cubic(line, m, bc, c, p3, depth + 1);
  }

  void path(const char* d, const Affine& m) {
    std::vector<glm::dvec2> line;
    glm::dvec2 cur(0.0), start(0.0), last_ctrl(0.0);
    char cmd = 0, prev = 0;
    auto flush = [&] {
      if (line.size() >= 2) add(std::move(line), m);
      line.clear();
    };
    const char* s = d;
    auto skip = [&] {
      while (*s && (std::isspace(uint8_t(*s)) || *s == ',')) ++s;
    };
    auto num = [&]() {
      skip();
      char* end = nullptr;
      const double x = std::strtod(s, &end);
      if (end == s) fail(std::string("bad path data near '") + std::string(s).substr(0, 20) + "'");
      if (!std::isfinite(x)) fail("non-finite number in path data");
      s = end;
      return x;
    };
    for (;;) {
      skip();
      if (!*s) break;
      if (std::isalpha(uint8_t(*s))) {
        cmd = *s++;
      } else if (cmd == 0) {
        fail("path data does not start with a command");
      } else if (cmd == 'M') {
        cmd = 'L';  // implicit lineto after moveto
      } else if (cmd == 'm') {
        cmd = 'l';
      } else if (cmd == 'Z' || cmd == 'z') {
        fail("numbers after a closepath command in path data");
      }
      const bool rel = std::islower(uint8_t(cmd));
      const glm::dvec2 o = rel ? cur : glm::dvec2(0.0);
      switch (std::toupper(uint8_t(cmd))) {
        case 'M': {
          flush();
          const double x = num(), y = num();
          cur = start = o + glm::dvec2(x, y);
          line.push_back(cur);
          break;
        }
        case 'L': {
          const double x = num(), y = num();
          if (line.empty()) line.push_back(cur);
          cur = o + glm::dvec2(x, y);
          line.push_back(cur);
          break;
        }
        case 'H': {
          const double x = num();
          if (line.empty()) line.push_back(cur);
          cur.x = (rel ? cur.x : 0.0) + x;
          line.push_back(cur);
          break;
        }
        case 'V': {
          const double y = num();
          if (line.empty()) line.push_back(cur);
          cur.y = (rel ? cur.y : 0.0) + y;
          line.push_back(cur);
          break;
        }
        case 'C': case 'S': case 'Q': case 'T': {
          const char up = char(std::toupper(uint8_t(cmd)));
          const char pu = char(std::toupper(uint8_t(prev)));
          glm::dvec2 c1, c2, p;
          if (line.empty()) line.push_back(cur);
          if (up == 'C') {
            c1 = o + glm::dvec2(num(), 0); c1.y = o.y + num();
            c2 = o + glm::dvec2(num(), 0); c2.y = o.y + num();
            p = o + glm::dvec2(num(), 0); p.y = o.y + num();
            cubic(line, cur, c1, c2, p);
            last_ctrl = c2;
          } else if (up == 'S') {
            c1 = (pu == 'C' || pu == 'S') ? 2.0 * cur - last_ctrl : cur;
            c2 = o + glm::dvec2(num(), 0); c2.y = o.y + num();
            p = o + glm::dvec2(num(), 0); p.y = o.y + num();
            cubic(line, cur, c1, c2, p);
            last_ctrl = c2;
          } else {
            glm::dvec2 q;
            if (up == 'Q') {
              q = o + glm::dvec2(num(), 0); q.y = o.y + num();
            } else {
              q = (pu == 'Q' || pu == 'T') ? 2.0 * cur - last_ctrl : cur;
            }
            p = o + glm::dvec2(num(), 0); p.y = o.y + num();
            cubic(line, cur, cur + (q - cur) * (2.0 / 3.0), p + (q - p) * (2.0 / 3.0), p);
            last_ctrl = q;
          }
          cur = p;
          break;
        }
        case 'Z': {
          if (!line.empty()) {
            line.push_back(start);
            flush();
          }
          cur = start;
          break;
        }
        case 'A':
          fail("elliptical arc commands (A/a) in path data are not supported");
        default:
          fail(std::string("unknown path command '") + cmd + "'");
      }
      prev = cmd;
    }
    flush();
  }

  std::vector<glm::dvec2> point_list(const char* s) const {
    const std::vector<double> v = numbers(s);
    if (v.size() % 2) fail("odd number of coordinates in a points list");
    std::vector<glm::dvec2> p;
    for (size_t i = 0; i + 1 < v.size(); i += 2) p.emplace_back(v[i], v[i + 1]);
    return p;
  }

  double attr(pugi::xml_node n, const char* name) const {
    const char* s = n.attribute(name).value();
    if (!*s) return 0.0;
    char* end = nullptr;
    const double x = std::strtod(s, &end);
    if (end == s || !std::isfinite(x)) fail(std::string("bad value of '") + name + "'");
    return x;
  }

  static bool is_definition(const std::string& name) {
    return name == "defs" || name == "symbol" || name == "clipPath" || name == "mask" ||
           name == "pattern" || name == "marker" || name == "metadata" || name == "title" ||
           name == "desc" || name == "style";
  }

  void element(pugi::xml_node n, const Affine& parent, bool via_use = false) {
    if (n.type() != pugi::node_element) return;
    const std::string name = n.name();
    if (!via_use && is_definition(name)) return;
    const Affine m = parent * transform_of(n);
    if (name == "path") {
      ++out.paths;
      path(n.attribute("d").value(), m);
    } else if (name == "polyline" || name == "polygon") {
      ++out.paths;
      std::vector<glm::dvec2> p = point_list(n.attribute("points").value());
      if (name == "polygon" && !p.empty()) p.push_back(p.front());
      if (p.size() >= 2) add(std::move(p), m);
    } else if (name == "line") {
      ++out.paths;
      add({{attr(n, "x1"), attr(n, "y1")}, {attr(n, "x2"), attr(n, "y2")}}, m);
    } else if (name == "rect") {
      ++out.paths;
      const double x = attr(n, "x"), y = attr(n, "y"), w = attr(n, "width"), h = attr(n, "height");
      add({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}, {x, y}}, m);
    } else if (name == "use") {
      std::string ref = n.attribute("xlink:href").value();
      if (ref.empty()) ref = n.attribute("href").value();
      if (ref.size() < 2 || ref[0] != '#') fail("<use> without a local reference");
      auto it = ids.find(ref.substr(1));
      if (it == ids.end()) fail("<use> of unknown id '" + ref + "'");
      if (++use_depth > 32) fail("<use> references nest too deep (a cycle?)");
      const Affine mu = m * matrix(1, 0, 0, 1, attr(n, "x"), attr(n, "y"));
      const std::string target = it->second.name();
      if (target == "symbol" || target == "g")
        for (pugi::xml_node c : it->second.children()) element(c, mu * transform_of(it->second), false);
      else
        element(it->second, mu, true);
      --use_depth;
    } else {  // svg, g, a, switch, … : containers
      for (pugi::xml_node c : n.children()) element(c, m);
    }
  }
};

SvgGeometry parse(const pugi::xml_document& doc, const std::string& source, const SvgReadOptions& opt) {
  Reader r{source, opt, {}, {}, 0};
  const pugi::xml_node root = doc.document_element();
  if (std::string(root.name()) != "svg") throw InputError(source, "not an SVG file (no <svg> root)");
  for (pugi::xpath_node x : doc.select_nodes("//*[@id]"))
    r.ids.emplace(x.node().attribute("id").value(), x.node());
  r.element(root, Affine(1.0));
  return r.out;
}

// Segments of B in a uniform grid, for nearest-distance queries.
struct SegmentGrid {
  std::vector<std::pair<glm::dvec2, glm::dvec2>> segs;
  glm::dvec2 lo{0.0};
  double cell = 1.0;
  int gx = 1, gy = 1;
  std::vector<std::vector<uint32_t>> cells;

  explicit SegmentGrid(const Polylines& lines, double min_cell) {
    glm::dvec2 hi(-INFINITY);
    lo = glm::dvec2(INFINITY);
    for (const auto& l : lines)
      for (size_t i = 0; i < l.size(); ++i) {
        lo = glm::min(lo, l[i]);
        hi = glm::max(hi, l[i]);
        if (i + 1 < l.size()) segs.emplace_back(l[i], l[i + 1]);
        else if (l.size() == 1) segs.emplace_back(l[i], l[i]);
      }
    if (segs.empty()) return;
    const glm::dvec2 size = hi - lo;
    const double area = std::max(size.x, tol::kDiffMinExtentPx) * std::max(size.y, tol::kDiffMinExtentPx);
    cell = std::max({min_cell, std::sqrt(area / double(segs.size())), std::max(size.x, size.y) / 2048.0});
    gx = std::max(1, int(std::ceil(size.x / cell)) + 1);
    gy = std::max(1, int(std::ceil(size.y / cell)) + 1);
    cells.resize(size_t(gx) * gy);
    for (uint32_t k = 0; k < segs.size(); ++k) insert(k);
  }

  int cx(double x) const { return std::clamp(int(std::floor((x - lo.x) / cell)), 0, gx - 1); }
  int cy(double y) const { return std::clamp(int(std::floor((y - lo.y) / cell)), 0, gy - 1); }

  // Every cell the segment passes through, row by row.
  void insert(uint32_t k) {
    const glm::dvec2 a = segs[k].first, b = segs[k].second;
    const int y0 = cy(std::min(a.y, b.y)), y1 = cy(std::max(a.y, b.y));
    for (int y = y0; y <= y1; ++y) {
      double xa = std::min(a.x, b.x), xb = std::max(a.x, b.x);
      if (a.y != b.y) {
        const double ylo = std::max(std::min(a.y, b.y), lo.y + y * cell);
        const double yhi = std::min(std::max(a.y, b.y), lo.y + (y + 1) * cell);
        const double ua = (ylo - a.y) / (b.y - a.y), ub = (yhi - a.y) / (b.y - a.y);
        xa = std::min(a.x + (b.x - a.x) * ua, a.x + (b.x - a.x) * ub);
        xb = std::max(a.x + (b.x - a.x) * ua, a.x + (b.x - a.x) * ub);
      }
      for (int x = cx(xa); x <= cx(xb); ++x) cells[size_t(y) * gx + x].push_back(k);
    }
  }

  static double dist(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) { return distance_to_segment(p, a, b); }

  // Distance from p to the nearest segment (inf when there are none): rings of cells
  // around p's cell until the ring is farther than the best found.
  double nearest(glm::dvec2 p) const {
    if (segs.empty()) return INFINITY;
    const int px = int(std::floor((p.x - lo.x) / cell)), py = int(std::floor((p.y - lo.y) / cell));
    // Distance from p to the grid box: rings closer than that are empty.
    const double ox = std::max({0.0, lo.x - p.x, p.x - (lo.x + gx * cell)});
    const double oy = std::max({0.0, lo.y - p.y, p.y - (lo.y + gy * cell)});
    const int r_min = std::max(0, int(std::floor(std::max(ox, oy) / cell)) - 1);
    const int r_max = std::max({gx, gy, std::abs(px) + gx, std::abs(py) + gy});
    double best = INFINITY;
    for (int r = r_min; r <= r_max; ++r) {
      if ((r - 1) * cell > best) break;
      auto visit = [&](int x, int y) {
        for (uint32_t k : cells[size_t(y) * gx + x])
          best = std::min(best, dist(p, segs[k].first, segs[k].second));
      };
      for (int y = std::max(0, py - r); y <= std::min(gy - 1, py + r); ++y) {
        if (y == py - r || y == py + r) {  // top and bottom rows of the ring: every cell
          for (int x = std::max(0, px - r); x <= std::min(gx - 1, px + r); ++x) visit(x, y);
        } else {  // the other rows: the two side cells
          if (px - r >= 0 && px - r < gx) visit(px - r, y);
          if (px + r >= 0 && px + r < gx) visit(px + r, y);
        }
      }
    }
    return best;
  }
};

double length_of(const Polylines& lines) {
  double L = 0;
  for (const auto& l : lines)
    for (size_t i = 0; i + 1 < l.size(); ++i) L += glm::length(l[i + 1] - l[i]);
  return L;
}

// Share of `from`'s length within tol of `to`, and the largest distance of `from` to `to`.
std::pair<double, double> directed(const Polylines& from, const SegmentGrid& to, const DiffOptions& opt) {
  // tol 0 asks for the same geometry: within the rounding of the distance itself.
  const double match = opt.tol_px > 0.0 ? opt.tol_px : tol::kDiffSamePx;
  const double step = std::max(tol::kDiffMinStepPx,
                               opt.tol_px > 0.0 ? std::min(opt.max_sample_step_px, opt.tol_px / 4.0)
                                                : opt.max_sample_step_px);
  double total = 0, within = 0, worst = 0;
  for (const auto& l : from) {
    if (l.size() == 1) worst = std::max(worst, to.nearest(l[0]));
    for (size_t i = 0; i + 1 < l.size(); ++i) {
      const glm::dvec2 a = l[i], b = l[i + 1];
      const double len = glm::length(b - a);
      worst = std::max({worst, to.nearest(a), to.nearest(b)});
      if (len == 0) continue;
      const int n = std::max(1, int(std::ceil(len / step)));
      int matched = 0;
      for (int k = 0; k < n; ++k) {
        const double d = to.nearest(a + (b - a) * ((k + 0.5) / n));
        worst = std::max(worst, d);
        if (d <= match) ++matched;
      }
      within += matched == n ? len : len * matched / n;  // exact when all match
      total += len;
    }
  }
  return {total > 0 ? within / total : 1.0, worst};
}

}  // namespace

SvgGeometry parse_svg_geometry(const std::string& text, const std::string& source,
                               const SvgReadOptions& opt) {
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_string(text.c_str());
  if (!res) throw InputError(source, std::string("not readable as XML: ") + res.description());
  return parse(doc, source, opt);
}

SvgGeometry read_svg_geometry(const std::string& path, const SvgReadOptions& opt) {
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_file(path.c_str());
  if (res.status == pugi::status_file_not_found || res.status == pugi::status_io_error)
    throw InputError(path, "cannot read the file");
  if (!res) throw InputError(path, std::string("not readable as XML: ") + res.description());
  return parse(doc, path, opt);
}

DiffResult diff_polylines(const Polylines& a, const Polylines& b, const DiffOptions& opt) {
  DiffResult r;
  const double min_cell = std::max(opt.tol_px, tol::kDiffMinStepPx);
  const SegmentGrid ga(a, min_cell), gb(b, min_cell);
  r.length_a = length_of(a);
  r.length_b = length_of(b);
  const auto [p, ha] = directed(a, gb, opt);
  const auto [q, hb] = directed(b, ga, opt);
  r.precision = p;
  r.recall = q;
  r.f1 = p + q > 0 ? 2 * p * q / (p + q) : 0.0;
  r.hausdorff = std::max(ha, hb);
  if (a.empty() != b.empty()) r.hausdorff = INFINITY;
  r.paths_a = a.size();
  r.paths_b = b.size();
  for (const auto& l : a) r.points_a += l.size();
  for (const auto& l : b) r.points_b += l.size();
  r.pass = r.precision >= opt.min_score && r.recall >= opt.min_score;
  return r;
}

DiffResult diff_geometry(const SvgGeometry& a, const SvgGeometry& b, const DiffOptions& opt) {
  DiffResult r = diff_polylines(a.polylines, b.polylines, opt);
  r.paths_a = a.paths;
  r.paths_b = b.paths;
  return r;
}

namespace {
std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}
}  // namespace

std::string diff_json(const DiffResult& r, const DiffOptions& opt) {
  std::ostringstream o;
  o << "{\"precision\": " << num(r.precision) << ", \"recall\": " << num(r.recall)
    << ", \"f1\": " << num(r.f1) << ", \"hausdorff_px\": " << num(r.hausdorff)
    << ", \"tol_px\": " << num(opt.tol_px) << ", \"min\": " << num(opt.min_score)
    << ", \"pass\": " << (r.pass ? "true" : "false") << ", \"length_a_px\": " << num(r.length_a)
    << ", \"length_b_px\": " << num(r.length_b) << ", \"paths_a\": " << r.paths_a
    << ", \"paths_b\": " << r.paths_b << ", \"points_a\": " << r.points_a
    << ", \"points_b\": " << r.points_b << "}\n";
  return o.str();
}

std::string diff_text(const DiffResult& r, const DiffOptions& opt) {
  std::ostringstream o;
  o << "precision " << num(r.precision) << " (share of A within " << num(opt.tol_px) << " px of B)\n"
    << "recall    " << num(r.recall) << " (share of B within " << num(opt.tol_px) << " px of A)\n"
    << "hausdorff " << (std::isfinite(r.hausdorff) ? num(r.hausdorff) + " px" : "inf") << "\n"
    << "paths     " << r.paths_a << " / " << r.paths_b << ", points " << r.points_a << " / "
    << r.points_b << "\n"
    << (r.pass ? "same" : "different") << " (both at least " << num(opt.min_score) << ": "
    << (r.pass ? "yes" : "no") << ")\n";
  return o.str();
}

}  // namespace inkline
