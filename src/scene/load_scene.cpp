#include "scene/load_scene.h"

// The scene file reader. Format: docs/scene-format.md.
//
// Layout: an ElementReader wraps one XML element and hands out its attributes, parsed and
// checked, remembering which were read so that finish() can report the rest as unknown.
// Each element has one read_* function; the elements allowed inside another are listed in a
// small table (kSceneElements, kTransformElements, kOutputElements). A new element is one
// function and one table row.

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <pugixml.hpp>

#include "core/errors.h"

namespace inkline {
namespace {

/// The only format version this reader knows (attribute version of <inkline>).
constexpr const char* kFormatVersion = "1";
/// Largest output (and ID image) side, in pixels.
constexpr int kMaxImageSidePx = 65536;
/// Field of view limits, exclusive [degrees].
constexpr double kMinFovDeg = 0.0;
constexpr double kMaxFovDeg = 180.0;
/// Crease angle limits, inclusive [degrees].
constexpr double kMinCreaseDeg = 0.0;
constexpr double kMaxCreaseDeg = 180.0;
/// Sine of the angle between up and the view direction below which they count as
/// parallel (glm::lookAt would build a degenerate basis).
constexpr double kMinUpViewSine = 1e-6;  // [1]
/// Output formats, by file extension.
const std::vector<std::string> kOutputFormats = {"svg", "pdf", "png"};

// ---------------------------------------------------------------------------------------
// Small text helpers.

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// Splits a list on commas if it has any, otherwise on whitespace. Pieces are trimmed;
/// an empty piece ("1,,2") is kept so that the caller reports it.
std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  if (text.find(',') != std::string::npos) {
    std::stringstream in(text);
    for (std::string piece; std::getline(in, piece, ',');) out.push_back(trim(piece));
    if (!text.empty() && text.back() == ',') out.push_back("");
  } else {
    std::istringstream in(text);
    for (std::string piece; in >> piece;) out.push_back(piece);
  }
  return out;
}

/// Parses a whole string as a finite double (locale-independent). Nothing on failure.
std::optional<double> parse_double(const std::string& text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || ptr != end || begin == end || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// Parses a whole string as a decimal int. Nothing on failure.
std::optional<int> parse_int(const std::string& text) {
  int v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return v;
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// ---------------------------------------------------------------------------------------
// The scene file's text, for line numbers.

struct SourceText {
  std::string file;  // as the user named it: every message starts with it
  std::string text;

  /// 1-based line of a byte offset into text.
  int line_of(ptrdiff_t offset) const {
    offset = std::clamp<ptrdiff_t>(offset, 0, static_cast<ptrdiff_t>(text.size()));
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
  }
};

// ---------------------------------------------------------------------------------------
// ElementReader: one element's attributes, parsed and checked, with leftovers reported.

class ElementReader {
 public:
  ElementReader(const SourceText& src, pugi::xml_node node) : src_(src), node_(node) {}

  pugi::xml_node node() const { return node_; }
  const SourceText& source() const { return src_; }
  std::string tag() const { return "<" + std::string(node_.name()) + ">"; }
  int line() const { return src_.line_of(node_.offset_debug()); }

  /// Throws an InputError about this element.
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(src_.file, tag() + ": " + what, line());
  }
  /// Throws an InputError about one attribute of this element.
  [[noreturn]] void fail(const char* attr, const std::string& what) const {
    throw InputError(src_.file, "attribute '" + std::string(attr) + "' of " + tag() + ": " + what,
                     line());
  }

  /// The attribute's text, if present; marks it as read.
  std::optional<std::string> take(const char* attr) {
    consumed_.insert(attr);
    const pugi::xml_attribute a = node_.attribute(attr);
    if (!a) return std::nullopt;
    return std::string(a.value());
  }

  /// The attribute's text; an error if absent or blank.
  std::string require(const char* attr) {
    const std::optional<std::string> v = take(attr);
    if (!v) fail("missing required attribute '" + std::string(attr) + "'");
    if (trim(*v).empty()) fail(attr, "must not be empty");
    return trim(*v);
  }

  /// A finite number, or fallback if absent.
  double number(const char* attr, double fallback) {
    const std::optional<std::string> v = take(attr);
    return v ? to_number(attr, *v) : fallback;
  }

  /// A list of exactly n finite numbers (n = 0: any count of at least one).
  std::vector<double> numbers(const char* attr, size_t n, const std::string& text) {
    const std::vector<std::string> pieces = split_list(text);
    if (pieces.empty() || (n > 0 && pieces.size() != n))
      fail(attr, "expected " + (n > 0 ? std::to_string(n) : std::string("some")) +
                     " numbers, got '" + text + "'");
    std::vector<double> out;
    for (const std::string& p : pieces) out.push_back(to_number(attr, p, text));
    return out;
  }

  /// A 3-vector "x,y,z", or fallback if absent.
  glm::dvec3 vec3(const char* attr, glm::dvec3 fallback) {
    const std::optional<std::string> v = take(attr);
    if (!v) return fallback;
    const std::vector<double> c = numbers(attr, 3, *v);
    return {c[0], c[1], c[2]};
  }

  /// A non-zero 3-vector (a direction), or fallback if absent.
  glm::dvec3 direction(const char* attr, glm::dvec3 fallback) {
    const glm::dvec3 d = vec3(attr, fallback);
    if (d == glm::dvec3(0.0)) fail(attr, "a direction must not be zero");
    return d;
  }

  /// "true" or "false", or fallback if absent.
  bool boolean(const char* attr, bool fallback) {
    const std::optional<std::string> v = take(attr);
    if (!v) return fallback;
    const std::string t = trim(*v);
    if (t == "true") return true;
    if (t == "false") return false;
    fail(attr, "expected 'true' or 'false', got '" + *v + "'");
  }

  /// One of the given words, or fallback if absent.
  std::string choice(const char* attr, const std::vector<std::string>& words,
                     const std::string& fallback) {
    const std::optional<std::string> v = take(attr);
    if (!v) return fallback;
    const std::string t = trim(*v);
    if (std::find(words.begin(), words.end(), t) != words.end()) return t;
    std::string list;
    for (const std::string& w : words) list += (list.empty() ? "'" : ", '") + w + "'";
    fail(attr, "expected one of " + list + ", got '" + *v + "'");
  }

  /// Reports the first attribute no read_* function asked for.
  void finish() const {
    std::string allowed;
    for (const std::string& name : consumed_) allowed += (allowed.empty() ? "" : ", ") + name;
    for (const pugi::xml_attribute a : node_.attributes())
      if (!consumed_.count(a.name()))
        fail("unknown attribute '" + std::string(a.name()) + "'" +
             (allowed.empty() ? " (it takes none)" : " (allowed: " + allowed + ")"));
  }

 private:
  double to_number(const char* attr, const std::string& piece,
                   const std::optional<std::string>& whole = std::nullopt) const {
    const std::optional<double> v = parse_double(trim(piece));
    if (!v)
      fail(attr, "'" + piece + "'" + (whole ? " in '" + *whole + "'" : std::string()) +
                     " is not a finite number");
    return *v;
  }

  const SourceText& src_;
  pugi::xml_node node_;
  std::set<std::string> consumed_;
};

/// A range check shared by the read_* functions: lo < v < hi (open) or lo <= v <= hi.
void check_range(ElementReader& r, const char* attr, double v, double lo, double hi, bool open,
                 const std::string& unit) {
  const bool ok = open ? (v > lo && v < hi) : (v >= lo && v <= hi);
  if (!ok)
    r.fail(attr, std::string("must be ") + (open ? "between " : "from ") + format_number(lo) +
                     (open ? " and " : " to ") + format_number(hi) +
                     (open ? " (exclusive)" : "") + unit + ", got " + format_number(v));
}

// ---------------------------------------------------------------------------------------
// Child elements: each parent lists the elements it allows in a table.

/// Reads one element (its attributes and children) into the context C.
template <typename C>
using ElementFn = std::function<void(ElementReader&, C&)>;

template <typename C>
struct ElementRule {
  ElementFn<C> read;
  bool repeatable = false;  // may appear more than once in its parent
};

template <typename C>
using ElementTable = std::map<std::string, ElementRule<C>>;

/// Reads every child of parent with the table's functions, in document order. Unknown
/// elements, repeated non-repeatable ones, and text are errors. An empty table makes a
/// leaf element (no children allowed).
template <typename C>
void read_children(ElementReader& parent, const ElementTable<C>& table, C& context) {
  std::map<std::string, int> first_line;
  for (const pugi::xml_node child : parent.node().children()) {
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
      ElementReader text(parent.source(), child);
      throw InputError(parent.source().file,
                       parent.tag() + ": unexpected text '" + trim(child.value()) + "'",
                       text.line());
    }
    if (child.type() != pugi::node_element) continue;  // comments, processing instructions
    ElementReader r(parent.source(), child);
    const auto rule = table.find(child.name());
    if (rule == table.end()) {
      std::string allowed;
      for (const auto& [name, _] : table) allowed += (allowed.empty() ? "<" : ", <") + name + ">";
      r.fail("unknown element in " + parent.tag() +
             (allowed.empty() ? " (it takes no child elements)" : " (allowed: " + allowed + ")"));
    }
    const auto [seen, first] = first_line.emplace(child.name(), r.line());
    if (!first && !rule->second.repeatable)
      r.fail("given twice (first at line " + std::to_string(seen->second) + ")");
    rule->second.read(r, context);
    r.finish();
  }
}

/// A leaf element: no children at all.
void no_children(ElementReader& r) {
  struct None {} none;
  read_children(r, ElementTable<None>{}, none);
}

// ---------------------------------------------------------------------------------------
// <mesh> and its transform children.

/// <translate v="x,y,z"/>
void read_translate(ElementReader& r, glm::dmat4& m) {
  const std::vector<double> v = r.numbers("v", 3, r.require("v"));
  m = glm::translate(glm::dmat4(1.0), glm::dvec3(v[0], v[1], v[2])) * m;
  no_children(r);
}

/// <rotate axis="x,y,z" deg="angle"/>: right-handed, about an axis through the origin.
void read_rotate(ElementReader& r, glm::dmat4& m) {
  r.require("axis");
  const glm::dvec3 axis = r.direction("axis", glm::dvec3(0.0, 0.0, 1.0));
  const std::vector<double> deg = r.numbers("deg", 1, r.require("deg"));
  m = glm::rotate(glm::dmat4(1.0), glm::radians(deg[0]), glm::normalize(axis)) * m;
  no_children(r);
}

/// <scale v="s"/> or <scale v="sx,sy,sz"/>: about the origin; factors must be non-zero.
void read_scale(ElementReader& r, glm::dmat4& m) {
  const std::string text = r.require("v");
  const std::vector<double> v = r.numbers("v", 0, text);
  if (v.size() != 1 && v.size() != 3) r.fail("v", "expected 1 or 3 numbers, got '" + text + "'");
  const glm::dvec3 s = v.size() == 1 ? glm::dvec3(v[0]) : glm::dvec3(v[0], v[1], v[2]);
  if (s.x == 0.0 || s.y == 0.0 || s.z == 0.0) r.fail("v", "scale factors must not be zero");
  m = glm::scale(glm::dmat4(1.0), s) * m;
  no_children(r);
}

/// <matrix v="16 numbers, row-major"/>: an affine matrix (last row 0 0 0 1).
void read_matrix(ElementReader& r, glm::dmat4& m) {
  const std::vector<double> v = r.numbers("v", 16, r.require("v"));
  glm::dmat4 a(1.0);
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) a[col][row] = v[row * 4 + col];  // glm is column-major
  if (glm::row(a, 3) != glm::dvec4(0.0, 0.0, 0.0, 1.0))
    r.fail("v", "the last row must be 0 0 0 1 (an affine transform)");
  m = a * m;
  no_children(r);
}

/// The transform elements inside <mesh>; applied to the mesh in the order listed.
const ElementTable<glm::dmat4> kTransformElements = {
    {"translate", {read_translate, true}},
    {"rotate", {read_rotate, true}},
    {"scale", {read_scale, true}},
    {"matrix", {read_matrix, true}},
};

/// Resolves a mesh path against the scene file's folder (absolute paths stay).
std::string resolve_mesh_path(const std::string& scene_file, const std::string& mesh_file) {
  const std::filesystem::path p(mesh_file);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::path(scene_file).parent_path() / p).lexically_normal().string();
}

/// style="NAME" silhouette-style= border-style= crease-style= (docs/styles.md).
void read_style_choice(ElementReader& r, StyleChoice& c) {
  for (auto [attr, field] : {std::pair{"style", &c.all}, {"silhouette-style", &c.silhouette},
                             {"border-style", &c.border}, {"crease-style", &c.crease}})
    if (const std::optional<std::string> v = r.take(attr)) {
      if (trim(*v).empty()) r.fail(attr, "must not be empty");
      *field = trim(*v);
    }
}

/// <mesh file="…" fit="true|false"> transforms… </mesh>
void read_mesh(ElementReader& r, Scene& scene) {
  SceneMesh mesh;
  mesh.file = resolve_mesh_path(scene.source, r.require("file"));
  mesh.fit = r.boolean("fit", mesh.fit);
  read_style_choice(r, mesh.style);
  read_children(r, kTransformElements, mesh.transform);
  if (glm::determinant(glm::dmat3(mesh.transform)) <= 0.0)
    r.fail("its transform mirrors or flattens the mesh (determinant <= 0): "
           "face orientation would be lost");
  scene.meshes.push_back(mesh);
}

// ---------------------------------------------------------------------------------------
// <camera>, <light>, <lines>, <output>.

/// <camera projection eye target up fov height near far/>
void read_camera(ElementReader& r, Scene& scene) {
  Camera& cam = scene.camera;
  cam.orthographic =
      r.choice("projection", {"perspective", "orthographic"}, "perspective") == "orthographic";
  cam.eye = r.vec3("eye", cam.eye);
  cam.target = r.vec3("target", cam.target);
  cam.up = r.direction("up", cam.up);
  if (cam.eye == cam.target) r.fail("target", "must differ from eye");
  const glm::dvec3 view = glm::normalize(cam.target - cam.eye);
  if (glm::length(glm::cross(view, glm::normalize(cam.up))) < kMinUpViewSine)
    r.fail("up", "must not be parallel to the view direction (target - eye)");

  if (cam.orthographic) {
    if (r.take("fov")) r.fail("fov", "applies to a perspective camera only");
    cam.ortho_height = r.number("height", cam.ortho_height);
    if (!(cam.ortho_height > 0.0)) r.fail("height", "must be positive");
  } else {
    if (r.take("height")) r.fail("height", "applies to an orthographic camera only");
    cam.fovy_deg = r.number("fov", cam.fovy_deg);
    check_range(r, "fov", cam.fovy_deg, kMinFovDeg, kMaxFovDeg, true, " degrees");
  }

  cam.near_plane = r.number("near", cam.near_plane);
  cam.far_plane = r.number("far", cam.far_plane);
  if (cam.near_plane < 0.0) r.fail("near", "must not be negative (0 = automatic)");
  if (cam.far_plane < 0.0) r.fail("far", "must not be negative (0 = automatic)");
  if (cam.near_plane > 0.0 && cam.far_plane > 0.0 && cam.far_plane <= cam.near_plane)
    r.fail("far", "must be greater than near");
  scene.camera_given = true;
  no_children(r);
}

/// <light direction="x,y,z"/>: towards an infinite light.
void read_light(ElementReader& r, Scene& scene) {
  r.require("direction");
  scene.light_dir = r.direction("direction", scene.light_dir);
  no_children(r);
}

/// <lines kinds="silhouette,border,crease" crease-angle="60"/>
void read_lines(ElementReader& r, Scene& scene) {
  if (const std::optional<std::string> kinds = r.take("kinds")) {
    std::string compact;  // "silhouette, border" -> "silhouette,border"
    for (const std::string& k : split_list(*kinds)) compact += (compact.empty() ? "" : ",") + k;
    if (split_list(*kinds).empty() || !parse_edge_kinds(compact, scene.lines.kinds))
      r.fail("kinds", "expected a comma-separated list of silhouette, border, crease, all or "
                      "none, got '" + *kinds + "'");
  }
  scene.lines.crease_angle_deg = r.number("crease-angle", scene.lines.crease_angle_deg);
  read_style_choice(r, scene.lines.style);
  check_range(r, "crease-angle", scene.lines.crease_angle_deg, kMinCreaseDeg, kMaxCreaseDeg,
              false, " degrees");
  no_children(r);
}

/// <link mode="hybrid" angle="45" gap="2" merge-angle="1" absorb="1" smooth="0"/> (docs/pipeline.md)
void read_link(ElementReader& r, Scene& scene) {
  LinkOptions& l = scene.link;
  if (const std::optional<std::string> mode = r.take("mode"))
    if (!parse_link_mode(mode->c_str(), l.mode))
      r.fail("mode", "expected hybrid or naive, got '" + *mode + "'");
  l.max_angle_deg = r.number("angle", l.max_angle_deg);
  l.max_gap_px = r.number("gap", l.max_gap_px);
  l.merge_angle_deg = r.number("merge-angle", l.merge_angle_deg);
  l.smooth_px = r.number("smooth", l.smooth_px);
  l.absorb_px = r.number("absorb", l.absorb_px);
  check_range(r, "angle", l.max_angle_deg, 0.0, 180.0, false, " degrees");
  check_range(r, "merge-angle", l.merge_angle_deg, 0.0, 180.0, false, " degrees");
  check_range(r, "gap", l.max_gap_px, 0.0, 1000.0, false, " px");
  check_range(r, "smooth", l.smooth_px, 0.0, 1000.0, false, " px");
  check_range(r, "absorb", l.absorb_px, 0.0, 1000.0, false, " px");
  no_children(r);
}

/// <hatch enabled="true" density="1" min-length="4" steps="10" tolerance="24" wiggle="1"/>:
/// pen-and-ink hatching; absent attributes keep HatchOptions' defaults.
void read_hatch(ElementReader& r, Scene& scene) {
  SceneHatch& h = scene.hatch;
  h.enabled = r.boolean("enabled", h.enabled);
  auto optional_number = [&r](const char* attr, std::optional<double>& v, double lo, double hi,
                              bool open, const std::string& unit) {
    if (!r.take(attr)) return;
    v = r.number(attr, 0.0);
    check_range(r, attr, *v, lo, hi, open, unit);
  };
  optional_number("density", h.density, 0.0, 100.0, false, "");
  if (h.density && *h.density == 0.0) r.fail("density", "must be greater than 0");
  optional_number("min-length", h.min_length_px, 0.0, 1000.0, false, " px");
  optional_number("tolerance", h.tolerance, 0.0, 255.0, false, " tone levels");
  if (h.tolerance && *h.tolerance == 0.0) r.fail("tolerance", "must be greater than 0");
  optional_number("wiggle", h.wiggle_px, 0.0, 1000.0, false, " px");
  std::optional<double> steps;
  optional_number("steps", steps, 1.0, 10000.0, false, "");
  if (steps && *steps != std::floor(*steps)) r.fail("steps", "must be a whole number");
  if (steps) h.steps = int(*steps);
  no_children(r);
}

/// The extension of a file pattern, lower case, without the dot.
std::string extension_of(const std::string& pattern) {
  const std::string ext = std::filesystem::path(pattern).extension().string();
  return ext.empty() ? ext : lower(ext.substr(1));
}

bool is_output_format(const std::string& f) {
  return std::find(kOutputFormats.begin(), kOutputFormats.end(), f) != kOutputFormats.end();
}

/// <file pattern="out/frame-####.svg"/> inside <output>.
void read_output_file(ElementReader& r, Scene& scene) {
  const std::string pattern = r.require("pattern");
  if (!is_output_format(extension_of(pattern)))
    r.fail("pattern", "the file extension must be .svg, .pdf or .png, got '" + pattern + "'");
  scene.output.patterns.push_back(pattern);
  no_children(r);
}

const ElementTable<Scene> kOutputElements = {
    {"file", {read_output_file, true}},
};

/// size="WxH" into the camera's width and height.
void read_size(ElementReader& r, Scene& scene) {
  const std::optional<std::string> text = r.take("size");
  if (!text) return;
  const std::string t = trim(*text);
  const auto x = t.find('x');
  const std::optional<int> w = x == std::string::npos ? std::nullopt : parse_int(t.substr(0, x));
  const std::optional<int> h = x == std::string::npos ? std::nullopt : parse_int(t.substr(x + 1));
  if (!w || !h || *w < 1 || *h < 1 || *w > kMaxImageSidePx || *h > kMaxImageSidePx)
    r.fail("size", "expected WIDTHxHEIGHT in pixels, each from 1 to " +
                       std::to_string(kMaxImageSidePx) + ", got '" + *text + "'");
  scene.camera.width = *w;
  scene.camera.height = *h;
}

/// name="inkline-out/x" formats="svg,pdf": one pattern per format, name + "." + format.
void read_name_and_formats(ElementReader& r, Scene& scene) {
  const std::optional<std::string> name = r.take("name");
  const std::optional<std::string> formats = r.take("formats");
  if (formats && !name) r.fail("formats", "needs a 'name' to add the extensions to");
  if (!name) return;
  if (trim(*name).empty()) r.fail("name", "must not be empty");
  const std::vector<std::string> list = split_list(formats.value_or("svg"));
  if (list.empty()) r.fail("formats", "must list at least one of svg, pdf, png");
  for (const std::string& f : list) {
    if (!is_output_format(f))
      r.fail("formats", "expected a comma-separated list of svg, pdf, png, got '" + *formats + "'");
    scene.output.patterns.push_back(trim(*name) + "." + f);
  }
}

/// <output size id-scale name formats> <file pattern/>… </output>
void read_output(ElementReader& r, Scene& scene) {
  read_size(r, scene);
  scene.id_scale = r.number("id-scale", scene.id_scale);
  if (!(scene.id_scale > 0.0)) r.fail("id-scale", "must be positive");
  const int longest = std::max(scene.camera.width, scene.camera.height);
  if (std::ceil(scene.id_scale * longest) > kMaxImageSidePx)
    r.fail("id-scale", "the ID image would be larger than " + std::to_string(kMaxImageSidePx) +
                           " px");
  read_name_and_formats(r, scene);
  read_children(r, kOutputElements, scene);
}

/// <style name preset mode width color opacity taper taper-length flare wiggle-… alpha-fade
/// texture depth-cue distance-cue max-spacing miter-limit/> (docs/styles.md): a named style,
/// from a preset (per kind) or the plain line, with the attributes set for every kind.
void read_style(ElementReader& r, Scene& scene) {
  const std::string name = r.require("name");
  if (scene.styles.count(name)) r.fail("name", "style '" + name + "' is defined twice");
  const std::optional<std::string> preset = r.take("preset");
  KindStyles k = KindStyles::all(Style{});
  if (preset) {
    const auto& names = style_preset_names();
    if (std::find(names.begin(), names.end(), trim(*preset)) == names.end())
      r.fail("preset", "expected ink, brush, sketchy or technical, got '" + *preset + "'");
    k = style_preset(trim(*preset));
  }
  auto file = [&](const char* attr) -> std::optional<std::string> {
    const std::optional<std::string> v = r.take(attr);
    if (!v) return std::nullopt;
    if (trim(*v).empty()) r.fail(attr, "must not be empty");
    return resolve_mesh_path(scene.source, trim(*v));
  };
  auto unit = [&](const char* attr, double& field) {
    field = r.number(attr, field);
    check_range(r, attr, field, 0.0, 1.0, false, "");
  };
  auto positive = [&](const char* attr, double& field, bool zero_ok) {
    field = r.number(attr, field);
    if (field < 0.0 || (!zero_ok && field == 0.0)) r.fail(attr, zero_ok ? "must not be negative" : "must be positive");
  };
  const std::optional<std::string> mode = r.take("mode");
  const std::optional<std::string> taper = r.take("taper");
  const std::optional<std::string> flare = r.take("flare");
  const std::optional<std::string> color = r.take("color");
  const bool has_width = !r.node().attribute("width").empty();
  const std::optional<std::string> wiggle_file = file("wiggle-file");
  const std::optional<std::string> texture = file("texture");
  for (Style* s : {&k.silhouette, &k.border, &k.crease}) {
    s->name = name;
    if (mode) s->mode = trim(*mode) == "centerline" ? StrokeMode::Centerline : StrokeMode::Outline;
    if (has_width) s->width_px = r.number("width", s->width_px);
    if (taper) s->taper = trim(*taper) == "inside" ? TaperMode::Inside
                          : trim(*taper) == "extend" ? TaperMode::Extend : TaperMode::None;
    if (flare) s->flare = trim(*flare) == "forward" ? FlareMode::Forward
                          : trim(*flare) == "symmetric" ? FlareMode::Symmetric : FlareMode::None;
    positive("taper-length", s->taper_length_px, true);
    positive("wiggle-amplitude", s->wiggle_amplitude_px, true);
    positive("wiggle-period", s->wiggle_period_px, false);
    unit("wiggle-width", s->wiggle_width);
    unit("alpha-fade", s->alpha_fade);
    unit("depth-cue", s->depth_cue);
    s->distance_cue = r.boolean("distance-cue", s->distance_cue);
    positive("max-spacing", s->max_spacing_px, false);
    s->miter_limit = r.number("miter-limit", s->miter_limit);
    if (s->miter_limit < 1.0) r.fail("miter-limit", "must be at least 1");
    if (color) {
      const std::vector<double> c = r.numbers("color", 0, *color);
      if (c.size() != 3 && c.size() != 4) r.fail("color", "expected R,G,B or R,G,B,A from 0 to 1");
      for (double v : c)
        if (v < 0.0 || v > 1.0) r.fail("color", "components must be from 0 to 1");
      s->color = {c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0};
    }
    if (wiggle_file) s->wiggle_file = *wiggle_file, s->wiggle_pattern.clear();
    if (texture) s->texture_file = *texture, s->texture_alpha.clear();
    load_style_files(*s);
  }
  if (mode && trim(*mode) != "outline" && trim(*mode) != "centerline")
    r.fail("mode", "expected outline or centerline, got '" + *mode + "'");
  if (taper && trim(*taper) != "none" && trim(*taper) != "inside" && trim(*taper) != "extend")
    r.fail("taper", "expected none, inside or extend, got '" + *taper + "'");
  if (flare && trim(*flare) != "none" && trim(*flare) != "forward" && trim(*flare) != "symmetric")
    r.fail("flare", "expected none, forward or symmetric, got '" + *flare + "'");
  if (has_width && !(k.silhouette.width_px > 0.0)) r.fail("width", "must be positive");
  scene.styles[name] = k;
  no_children(r);
}

/// The elements inside <inkline>.
const ElementTable<Scene> kSceneElements = {
    {"mesh", {read_mesh, true}},
    {"camera", {read_camera, false}},
    {"light", {read_light, false}},
    {"lines", {read_lines, false}},
    {"link", {read_link, false}},
    {"output", {read_output, false}},
    {"style", {read_style, true}},
    {"hatch", {read_hatch, false}},
};

// ---------------------------------------------------------------------------------------
// The document.

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "no such file (or not a regular file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The <inkline> root element, checked: the only top-level element, known version.
pugi::xml_node root_element(const SourceText& src, const pugi::xml_document& doc) {
  const pugi::xml_node root = doc.document_element();
  if (!root) throw InputError(src.file, "no XML element: expected <inkline>");
  for (const pugi::xml_node n : doc.children()) {
    if (n.type() == pugi::node_element && n != root)
      throw InputError(src.file, "a second top-level element <" + std::string(n.name()) +
                                     ">: only one <inkline> is allowed",
                       src.line_of(n.offset_debug()));
  }
  if (std::string(root.name()) != "inkline")
    throw InputError(src.file, "the top-level element must be <inkline>, got <" +
                                   std::string(root.name()) + ">",
                     src.line_of(root.offset_debug()));
  return root;
}

}  // namespace

Scene load_scene(const std::string& path) {
  const SourceText src{path, read_text(path)};

  // Without parse_eol, offsets stay those of the file text ("\r\n" is not folded).
  pugi::xml_document doc;
  const unsigned options = pugi::parse_default & ~pugi::parse_eol;
  const pugi::xml_parse_result parsed =
      doc.load_buffer(src.text.data(), src.text.size(), options, pugi::encoding_utf8);
  if (!parsed)
    throw InputError(path, std::string("malformed XML: ") + parsed.description(),
                     src.line_of(parsed.offset));

  ElementReader root(src, root_element(src, doc));
  const std::optional<std::string> version = root.take("version");
  if (version && trim(*version) != kFormatVersion)
    root.fail("version", "this inkline reads version " + std::string(kFormatVersion) +
                             ", got '" + *version + "'");
  root.finish();

  Scene scene;
  scene.source = path;
  read_children(root, kSceneElements, scene);
  if (scene.meshes.empty()) root.fail("no <mesh>: a scene needs at least one");
  return scene;
}

bool is_scene_file(const std::string& path) {
  const std::string ext = extension_of(path);
  return ext == "xml" || ext == "scene";
}

}  // namespace inkline
