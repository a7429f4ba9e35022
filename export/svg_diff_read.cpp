// inkline diff's SVG reader (export/svg_diff.h): the characters checked, then the element
// tree walked with an explicit stack, every path turned into polylines in the root's units.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <unordered_map>

#include <pugixml.hpp>

#include "core/errors.h"
#include "core/input_file.h"
#include "core/limits.h"
#include "core/math.h"
#include "core/tolerances.h"
#include "export/svg_diff.h"

namespace inkline {
namespace {

using Affine = glm::dmat3;  // 2D affine transform, column-major, acting on (x, y, 1)

glm::dvec2 apply(const Affine& m, glm::dvec2 p) { return glm::dvec2(m * glm::dvec3(p, 1.0)); }

Affine matrix(double a, double b, double c, double d, double e, double f) {
  return Affine(glm::dvec3(a, b, 0), glm::dvec3(c, d, 0), glm::dvec3(e, f, 1));
}

// One line of printable ASCII: at most `max` characters of s, other bytes as \xHH, "..." when
// cut, so that a message never spans lines nor echoes the file.
bool is_wsp(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Length of the SVG number at s ([+-] digits [. digits] [e [+-] digits]), 0 when none.
size_t number_length(const char* s) {
  const char* p = s + (*s == '+' || *s == '-');
  const char* int_start = p;
  while (is_digit(*p)) ++p;
  bool digits = p > int_start;
  if (*p == '.') {
    const char* frac = ++p;
    while (is_digit(*p)) ++p;
    digits = digits || p > frac;
  }
  if (!digits) return 0;
  if (*p == 'e' || *p == 'E') {
    const char* q = p + 1 + (p[1] == '+' || p[1] == '-');
    if (is_digit(*q)) {
      while (is_digit(*q)) ++q;
      p = q;
    }
  }
  return size_t(p - s);
}

// XML 1.0 allows no control character but tab, LF and CR, raw or as a character reference.
// pugixml accepts both, and &#0; ends an attribute's value early (a path cut short), so they
// are refused before parsing. Works on the file's code units (UTF-8, UTF-16 or UTF-32 by BOM
// or by the first '<'), since everything checked is ASCII.
struct CharacterCheck {
  std::string_view buf;
  size_t width = 1, start = 0;
  bool big_endian = false;

  explicit CharacterCheck(std::string_view b) : buf(b) {
    auto is = [&](std::initializer_list<int> bytes) {
      size_t i = 0;
      for (int v : bytes)
        if (i >= buf.size() || uint8_t(buf[i++]) != v) return false;
      return true;
    };
    if (is({0xEF, 0xBB, 0xBF})) start = 3;
    else if (is({0x00, 0x00, 0xFE, 0xFF})) width = 4, big_endian = true, start = 4;
    else if (is({0xFF, 0xFE, 0x00, 0x00})) width = 4, start = 4;
    else if (is({0xFE, 0xFF})) width = 2, big_endian = true, start = 2;
    else if (is({0xFF, 0xFE})) width = 2, start = 2;
    else if (is({0x00, 0x00, 0x00, 0x3C})) width = 4, big_endian = true;
    else if (is({0x3C, 0x00, 0x00, 0x00})) width = 4;
    else if (is({0x00, 0x3C})) width = 2, big_endian = true;
    else if (is({0x3C, 0x00})) width = 2;
  }

  uint32_t unit(size_t i) const {  // the i-th code unit (0 past the end)
    const size_t at = start + i * width;
    if (at + width > buf.size()) return 0;
    uint32_t u = 0;
    for (size_t k = 0; k < width; ++k)
      u |= uint32_t(uint8_t(buf[at + (big_endian ? width - 1 - k : k)])) << (8 * k);
    return u;
  }

  static bool allowed(uint32_t c) {  // XML 1.0 Char
    return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
           (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
  }

  // Throws InputError naming source and the line of the first forbidden character.
  void run(const std::string& source) const {
    const size_t n = (buf.size() - std::min(start, buf.size())) / width;
    int line = 1;
    for (size_t i = 0; i < n; ++i) {
      const uint32_t c = unit(i);
      if (c == '\n') ++line;
      if (c < 0x20 && !allowed(c)) {
        char what[96];
        std::snprintf(what, sizeof what, "control character U+%04X (not allowed in XML)", unsigned(c));
        throw InputError(source, what, line);
      }
      if (c != '&' || unit(i + 1) != '#') continue;
      const bool hex = unit(i + 2) == 'x';
      uint64_t v = 0;
      size_t k = i + 2 + hex;
      std::string ref = hex ? "&#x" : "&#";
      for (;; ++k) {
        const uint32_t d = unit(k);
        const bool dec = d >= '0' && d <= '9';
        const bool hx = hex && ((d >= 'a' && d <= 'f') || (d >= 'A' && d <= 'F'));
        if (!dec && !hx) break;
        if (ref.size() < kQuotedChars) ref += char(d);
        const uint64_t digit = dec ? d - '0' : (d | 0x20) - 'a' + 10;
        v = std::min<uint64_t>(v * (hex ? 16 : 10) + digit, 0x110000);  // saturates past Unicode
      }
      if (unit(k) != ';' || k == i + 2 + hex) continue;  // not a reference: pugixml keeps it as text
      if (!allowed(uint32_t(v)))
        throw InputError(source, "character reference '" + ref + ";' is not an XML character", line);
    }
  }
};

// 1-based line of a byte offset into the file (0 when the file is not 8-bit text).
int line_of(std::string_view buf, ptrdiff_t offset) {
  if (offset < 0 || size_t(offset) > buf.size() || CharacterCheck(buf).width != 1) return 0;
  int line = 1;
  for (ptrdiff_t i = 0; i < offset; ++i) line += buf[size_t(i)] == '\n';
  return line;
}

struct Reader {
  std::string source;  // escaped: one line
  std::string_view text;
  SvgReadOptions opt;
  std::unordered_map<std::string, pugi::xml_node> ids;
  SvgGeometry out;
  long visited = 0;
  pugi::xml_node at;  // the element being read, for the line in messages
  bool layer_found = false;  // a group of SvgReadOptions::layer was met

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source, what, at ? line_of(text, at.offset_debug()) : 0);
  }

  // Reads one number at s (after separators), advancing s; fails naming `what`.
  double number(const char*& s, const char* what) const {
    while (is_wsp(*s) || *s == ',') ++s;
    const size_t n = number_length(s);
    char* end = nullptr;
    const double x = n ? std::strtod(s, &end) : 0.0;
    if (!n || end != s + n) fail(std::string("bad number in ") + what + " near '" + escaped(s) + "'");
    if (!std::isfinite(x)) fail(std::string("non-finite number in ") + what + " near '" + escaped(s) + "'");
    s = end;
    return x;
  }

  // Numbers in a list ("1,2 3-4.5.5e1").
  std::vector<double> numbers(const char* s, const char* what) const {
    std::vector<double> v;
    for (;;) {
      while (is_wsp(*s) || *s == ',') ++s;
      if (!*s) return v;
      v.push_back(number(s, what));
    }
  }

  Affine transform_of(pugi::xml_node n) const {
    Affine m(1.0);
    const char* s = n.attribute("transform").value();
    for (;;) {
      while (is_wsp(*s) || *s == ',') ++s;
      if (!*s) return m;
      const char* open = std::strchr(s, '(');
      const char* close = open ? std::strchr(open, ')') : nullptr;
      if (!close) fail("bad transform near '" + escaped(s) + "'");
      std::string name(s, open);
      while (!name.empty() && is_wsp(name.back())) name.pop_back();
      const std::vector<double> a = numbers(std::string(open + 1, close).c_str(), "a transform");
      auto need = [&](size_t lo, size_t hi) {
        if (a.size() < lo || a.size() > hi) fail("transform '" + escaped(name) + "' has the wrong number of values");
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
        fail("unknown transform '" + escaped(name) + "'");
      }
      m = m * t;
      s = close + 1;
    }
  }

  // p in the root's units, checked finite.
  glm::dvec2 to_root(const Affine& m, glm::dvec2 p) const {
    const glm::dvec2 q = apply(m, p);
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) fail("non-finite coordinate after the transforms");
    return q;
  }

  void check_points(size_t pending) const {
    if (out.points + pending > size_t(limits::kMaxSvgPoints))
      fail("more than " + std::to_string(limits::kMaxSvgPoints) + " points after flattening curves");
  }

  void add(std::vector<glm::dvec2> line) {
    if (line.empty()) return;
    check_points(line.size());
    out.points += line.size();
    out.polylines.push_back(std::move(line));
  }

  // Appends the cubic Bézier p[0] … p[3] (root units) after p[0], flattened by halving until
  // both inner control points lie within the tolerance of the chord *segment*: the curve lies
  // in its control points' hull, so it is then within the tolerance of the chord, and the
  // chord of it. Works on the points scaled by a power of two (exact) so that no difference
  // overflows; at most kDiffMaxFlattenDepth levels, one stack entry per level.
  void cubic(std::vector<glm::dvec2>& line, const std::array<glm::dvec2, 4>& p) {
    double mag = 0.0;
    glm::dvec2 lo(INFINITY), hi(-INFINITY);
    for (glm::dvec2 q : p) {
      mag = std::max({mag, std::abs(q.x), std::abs(q.y)});
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
    int e = 0;
    std::frexp(mag, &e);
    const double extent = std::ldexp(std::max(hi.x - lo.x, hi.y - lo.y), -e);  // hi - lo may overflow: scaled after
    const double tol = std::max({std::ldexp(opt.flatten_tol_px, -e),
                                 tol::kDiffFlattenRel * (std::isfinite(extent) ? extent : 2.0),
                                 tol::kDiffSameRel * std::ldexp(mag, -e)});
    struct Piece {
      std::array<glm::dvec2, 4> q;
      int depth;
    };
    Piece whole{{}, 0};
    for (int i = 0; i < 4; ++i) whole.q[i] = glm::dvec2(std::ldexp(p[i].x, -e), std::ldexp(p[i].y, -e));
    std::vector<Piece> stack{whole};
    while (!stack.empty()) {
      const Piece c = stack.back();
      stack.pop_back();
      const std::array<glm::dvec2, 4>& q = c.q;
      if (c.depth >= tol::kDiffMaxFlattenDepth ||
          std::max(distance_to_segment(q[1], q[0], q[3]), distance_to_segment(q[2], q[0], q[3])) <= tol) {
        check_points(line.size() + 1);
        line.emplace_back(std::ldexp(q[3].x, e), std::ldexp(q[3].y, e));
        continue;
      }
      const glm::dvec2 a = (q[0] + q[1]) * 0.5, b = (q[1] + q[2]) * 0.5, d = (q[2] + q[3]) * 0.5;
      const glm::dvec2 ab = (a + b) * 0.5, bd = (b + d) * 0.5, m = (ab + bd) * 0.5;
      stack.push_back({{m, bd, d, q[3]}, c.depth + 1});  // the second half after the first
      stack.push_back({{q[0], a, ab, m}, c.depth + 1});
    }
    line.back() = p[3];  // exactly the end point, whatever the scaling did to it
  }

  void path(const char* d, const Affine& m) {
    std::vector<glm::dvec2> line;                  // root units
    glm::dvec2 cur(0.0), start(0.0), last_ctrl(0.0);  // the path's own units
    char cmd = 0, prev = 0;
    const char* s = d;
    auto flush = [&] {
      if (line.size() >= 2) add(std::move(line));
      line.clear();
    };
    auto begin = [&] {
      if (line.empty()) line.push_back(to_root(m, cur));
    };
    auto put = [&](glm::dvec2 p) {
      check_points(line.size() + 1);
      line.push_back(to_root(m, p));
    };
    auto pt = [&](glm::dvec2 o) {
      const double x = number(s, "path data");
      return o + glm::dvec2(x, number(s, "path data"));
    };
    for (;;) {
      while (is_wsp(*s) || *s == ',') ++s;
      if (!*s) break;
      if (std::isalpha(uint8_t(*s))) {
        cmd = *s++;
      } else if (cmd == 0) {
        fail("path data does not start with a command (near '" + escaped(s) + "')");
      } else if (cmd == 'M') {
        cmd = 'L';  // implicit lineto after moveto
      } else if (cmd == 'm') {
        cmd = 'l';
      } else if (cmd == 'Z' || cmd == 'z') {
        fail("numbers after a closepath command in path data (near '" + escaped(s) + "')");
      }
      const bool rel = std::islower(uint8_t(cmd));
      const glm::dvec2 o = rel ? cur : glm::dvec2(0.0);
      const char up = char(std::toupper(uint8_t(cmd))), pu = char(std::toupper(uint8_t(prev)));
      switch (up) {
        case 'M':
          flush();
          cur = start = pt(o);
          put(cur);
          break;
        case 'L':
          begin();
          cur = pt(o);
          put(cur);
          break;
        case 'H':
          begin();
          cur.x = o.x + number(s, "path data");
          put(cur);
          break;
        case 'V':
          begin();
          cur.y = o.y + number(s, "path data");
          put(cur);
          break;
        case 'C': case 'S': case 'Q': case 'T': {
          begin();
          glm::dvec2 c1, c2, p;
          if (up == 'C' || up == 'S') {
            c1 = up == 'C' ? pt(o) : (pu == 'C' || pu == 'S') ? 2.0 * cur - last_ctrl : cur;
            c2 = pt(o);
            p = pt(o);
            last_ctrl = c2;
          } else {
            const glm::dvec2 q = up == 'Q' ? pt(o) : (pu == 'Q' || pu == 'T') ? 2.0 * cur - last_ctrl : cur;
            p = pt(o);
            c1 = cur + (q - cur) * (2.0 / 3.0);
            c2 = p + (q - p) * (2.0 / 3.0);
            last_ctrl = q;
          }
          cubic(line, {to_root(m, cur), to_root(m, c1), to_root(m, c2), to_root(m, p)});
          cur = p;
          break;
        }
        case 'Z':
          if (!line.empty()) {
            line.push_back(to_root(m, start));
            flush();
          }
          cur = start;
          break;
        case 'A':
          fail("elliptical arc commands (A/a) in path data are not supported");
        default:
          fail("unknown path command '" + escaped(std::string_view(&cmd, 1)) + "'");
      }
      prev = cmd;
    }
    flush();
  }

  std::vector<glm::dvec2> point_list(const char* s, const Affine& m) const {
    const std::vector<double> v = numbers(s, "a points list");
    if (v.size() % 2) fail("odd number of coordinates in a points list");
    check_points(v.size() / 2 + 1);
    std::vector<glm::dvec2> p;
    for (size_t i = 0; i + 1 < v.size(); i += 2) p.push_back(to_root(m, {v[i], v[i + 1]}));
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

  static bool is_definition(std::string_view name) {
    return name == "defs" || name == "symbol" || name == "clipPath" || name == "mask" ||
           name == "pattern" || name == "marker" || name == "metadata" || name == "title" ||
           name == "desc" || name == "style";
  }

  // A node to read: one node, or `node` and its following siblings.
  struct Frame {
    pugi::xml_node node;
    Affine m;
    int depth;      // nesting level, levels entered through <use> included
    int use_depth;  // <use> references followed to get here
    bool via_use;   // the target of a <use> (read even when a definition)
    bool siblings;
    bool in_layer;  // inside the layer read (SvgReadOptions::layer), or no layer asked for
  };

  // Every node of the drawing in document order, <use> expanded, with an explicit stack: the
  // nesting depth and <use> chain are limited, and every node visited counts against the
  // element budget (limits.h), so neither deep nor exponential input can exhaust the stack,
  // memory or time.
  void walk(pugi::xml_node root) {
    std::vector<Frame> stack{{root, Affine(1.0), 1, 0, false, false, opt.layer.empty()}};
    while (!stack.empty()) {
      Frame& top = stack.back();
      if (!top.node) {
        stack.pop_back();
        continue;
      }
      const Frame f = top;
      if (f.siblings) top.node = f.node.next_sibling();
      else stack.pop_back();
      visit(f, stack);
    }
  }

  void visit(const Frame& f, std::vector<Frame>& stack) {
    if (++visited > limits::kMaxSvgElements)
      fail("more than " + std::to_string(limits::kMaxSvgElements) + " elements after <use> expansion");
    const pugi::xml_node n = f.node;
    if (n.type() != pugi::node_element) return;
    at = n;
    if (f.depth > limits::kMaxSvgNestingDepth)
      fail("elements nest deeper than " + std::to_string(limits::kMaxSvgNestingDepth) + " levels");
    const std::string_view name = n.name();
    if (!f.via_use && is_definition(name)) return;
    const Affine m = f.m * transform_of(n);
    const bool drawn = f.in_layer;
    if (!drawn && (name == "path" || name == "polyline" || name == "polygon" || name == "line" || name == "rect")) {
      return;
    } else if (name == "path") {
      ++out.paths;
      path(n.attribute("d").value(), m);
    } else if (name == "polyline" || name == "polygon") {
      ++out.paths;
      std::vector<glm::dvec2> p = point_list(n.attribute("points").value(), m);
      if (name == "polygon" && !p.empty()) p.push_back(p.front());
      if (p.size() >= 2) add(std::move(p));
    } else if (name == "line") {
      ++out.paths;
      add({to_root(m, {attr(n, "x1"), attr(n, "y1")}), to_root(m, {attr(n, "x2"), attr(n, "y2")})});
    } else if (name == "rect") {
      ++out.paths;
      const double x = attr(n, "x"), y = attr(n, "y"), w = attr(n, "width"), h = attr(n, "height");
      std::vector<glm::dvec2> r;
      for (glm::dvec2 c : {glm::dvec2(x, y), {x + w, y}, {x + w, y + h}, {x, y + h}, {x, y}}) r.push_back(to_root(m, c));
      add(std::move(r));
    } else if (name == "use") {
      std::string ref = n.attribute("xlink:href").value();
      if (ref.empty()) ref = n.attribute("href").value();
      if (ref.size() < 2 || ref[0] != '#') fail("<use> without a local reference");
      auto it = ids.find(ref.substr(1));
      if (it == ids.end()) fail("<use> of unknown id '" + escaped(ref) + "'");
      if (f.use_depth >= limits::kMaxSvgUseDepth)
        fail("<use> references nest deeper than " + std::to_string(limits::kMaxSvgUseDepth) + " (a cycle?)");
      const Affine mu = m * matrix(1, 0, 0, 1, attr(n, "x"), attr(n, "y"));
      const pugi::xml_node target = it->second;
      const std::string_view tname = target.name();
      if (tname == "symbol" || tname == "g")
        stack.push_back({target.first_child(), mu * transform_of(target), f.depth + 1, f.use_depth + 1, false,
                         true, drawn || in_layer(target)});
      else
        stack.push_back({target, mu, f.depth + 1, f.use_depth + 1, true, false, drawn});
    } else {  // svg, g, a, switch, … : containers
      stack.push_back({n.first_child(), m, f.depth + 1, f.use_depth, false, true, drawn || in_layer(n)});
    }
  }

  // Whether n is a group of the layer read: a <g> whose id contains SvgReadOptions::layer.
  bool in_layer(pugi::xml_node n) {
    if (opt.layer.empty() || std::string_view(n.name()) != "g") return false;
    const bool yes = std::string_view(n.attribute("id").value()).find(opt.layer) != std::string_view::npos;
    layer_found = layer_found || yes;
    return yes;
  }

  // Every element with an id, first one wins (document order, without recursion).
  void collect_ids(pugi::xml_node root) {
    for (pugi::xml_node n = root; n;) {
      if (n.type() == pugi::node_element && n.attribute("id")) ids.emplace(n.attribute("id").value(), n);
      if (n.first_child()) {
        n = n.first_child();
        continue;
      }
      while (n && n != root && !n.next_sibling()) n = n.parent();
      n = (n && n != root) ? n.next_sibling() : pugi::xml_node();
    }
  }
};

SvgGeometry parse(std::string_view text, const std::string& source, const SvgReadOptions& opt) {
  const std::string name = escaped(source, source.size());
  CharacterCheck(text).run(name);
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_buffer(text.data(), text.size());
  if (!res)
    throw InputError(name, std::string("not readable as XML: ") + res.description(), line_of(text, res.offset));
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "svg") throw InputError(name, "not an SVG file (no <svg> root)");
  Reader r{name, text, opt, {}, {}, 0, {}};
  r.collect_ids(root);
  r.walk(root);
  if (!opt.layer.empty() && !r.layer_found)
    throw InputError(name, "no layer " + quote(opt.layer) + ": no <g> whose id contains it");
  return std::move(r.out);
}

}  // namespace

SvgGeometry parse_svg_geometry(const std::string& text, const std::string& source,
                               const SvgReadOptions& opt) {
  return parse(text, source, opt);
}

SvgGeometry read_svg_geometry(const std::string& path, const SvgReadOptions& opt) {
  return parse(read_input_file(path, limits::kMaxSvgFileBytes, "SVG file"), path, opt);
}

}  // namespace inkline
