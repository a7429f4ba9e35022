#include "scene/load_scene.h"

// The scene file reader. Format: docs/scene-format.md.
//
// Layout: an ElementReader wraps one XML element and hands out its attributes, remembering
// which were read so that finish() can report the rest as unknown. The attributes that set
// a value come from the settings tables (scene/settings.h) through read_settings(); each
// element's read_* function adds only what no single attribute can say (checks between
// attributes, child elements). The elements allowed inside another are listed in a small
// table (kSceneElements, kTransformElements, kOutputElements). A new attribute is one row
// in settings.cpp; a new element is one read_* function and one table row here.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <pugixml.hpp>

#include "core/errors.h"
#include "core/input_file.h"
#include "core/limits.h"
#include "core/math.h"
#include "core/tolerances.h"
#include "scene/parse_text.h"
#include "scene/settings.h"
#include "scene/style_files.h"
#include "scene/wave_surface.h"

namespace inkline {
namespace {

/// The only format version this reader knows (attribute version of <inkline>).
constexpr const char* kFormatVersion = "1";

// ---------------------------------------------------------------------------------------
// The scene file's text, for line numbers.

class SourceText {
 public:
  SourceText(std::string file, std::string text) : file(std::move(file)), text(std::move(text)) {
    for (size_t i = 0; i < this->text.size(); ++i)
      if (this->text[i] == '\n') line_ends_.push_back(i);
  }
  std::string file;  // as the user named it: every message starts with it
  std::string text;

  /// 1-based line of a byte offset into text (a binary search: messages and the checks of
  /// repeated elements ask for many).
  int line_of(ptrdiff_t offset) const {
    offset = std::clamp<ptrdiff_t>(offset, 0, static_cast<ptrdiff_t>(text.size()));
    return 1 + int(std::lower_bound(line_ends_.begin(), line_ends_.end(), size_t(offset)) - line_ends_.begin());
  }

 private:
  std::vector<size_t> line_ends_;  // offsets of the '\n's
};

// ---------------------------------------------------------------------------------------
// ElementReader: one element's attributes, parsed and checked, with leftovers reported.

class ElementReader {
 public:
  ElementReader(const SourceText& src, pugi::xml_node node) : src_(src), node_(node) {
    std::set<std::string_view> names;  // XML forbids an attribute twice; pugixml keeps both
    for (const pugi::xml_attribute a : node_.attributes())
      if (!names.insert(a.name()).second) fail("attribute " + quote(a.name()) + " is given twice");
  }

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

  /// A list of exactly n finite numbers (n = 0: any count of at least one).
  std::vector<double> numbers(const char* attr, size_t n, const std::string& text) {
    NumberList list = parse_numbers(text, n);
    if (!list.error.empty()) fail(attr, list.error);
    return std::move(list.values);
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

  /// Whether the element has the attribute (without reading it).
  bool has(const char* attr) const { return !node_.attribute(attr).empty(); }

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
  const SourceText& src_;
  pugi::xml_node node_;
  std::set<std::string> consumed_;
};

/// Reads the attributes of r that the settings table gives for `element` into target:
/// each present attribute through its setting's parser and range, a required one missing
/// is an error. Rows read by the element's own reader (custom) are skipped.
template <class T>
void read_settings(ElementReader& r, const std::vector<Setting<T>>& table, T& target,
                   const std::string& element) {
  for (const Setting<T>& s : table) {
    if (s.custom || s.attribute.empty() || s.element != element) continue;
    const std::optional<std::string> v = r.take(s.attribute.c_str());
    if (!v) {
      if (s.required) r.fail("missing required attribute " + quote(s.attribute));
      continue;
    }
    s.set(target, *v, [&](const std::string& what) { r.fail(s.attribute.c_str(), what); });
  }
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
                       parent.tag() + ": unexpected text " + quote(trim(child.value())),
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
  m = glm::rotate(glm::dmat4(1.0), radians(deg[0]), glm::normalize(axis)) * m;
  no_children(r);
}

/// <scale v="s"/> or <scale v="sx,sy,sz"/>: about the origin; factors must be non-zero.
void read_scale(ElementReader& r, glm::dmat4& m) {
  const std::string text = r.require("v");
  const std::vector<double> v = r.numbers("v", 0, text);
  if (v.size() != 1 && v.size() != 3) r.fail("v", "expected 1 or 3 numbers, got " + quote(text));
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

/// <mesh file="…" fit="true|false" style…> transforms… </mesh>, or a mesh made in code
/// instead of a file: <mesh procedural="wave" size cells amplitude …> (the wave's attributes
/// are read only then, so that on a file mesh they are unknown).
void read_mesh(ElementReader& r, Scene& scene) {
  SceneMesh mesh;
  read_settings(r, mesh_settings(), mesh, "mesh");
  if (mesh.file.empty() && mesh.procedural.empty())
    r.fail("missing required attribute 'file' (or 'procedural', a mesh made by inkline)");
  if (!mesh.file.empty() && !mesh.procedural.empty())
    r.fail("procedural", "a mesh is either a file or procedural: give one of 'file' and 'procedural'");
  if (!mesh.file.empty()) mesh.file = resolve_mesh_path(scene.source, mesh.file);
  if (mesh.procedural == "wave") {
    read_settings(r, wave_settings(), mesh, "mesh");
    if (const std::string problem = wave_problem(mesh.wave); !problem.empty()) r.fail("wavelength", problem);
  }
  read_settings(r, style_choice_settings(), mesh.style, "");
  read_children(r, kTransformElements, mesh.transform);
  if (glm::determinant(glm::dmat3(mesh.transform)) <= 0.0)
    r.fail("its transform mirrors or flattens the mesh (determinant <= 0): "
           "face orientation would be lost");
  scene.meshes.push_back(mesh);
}

// ---------------------------------------------------------------------------------------
// <camera>, <light>, <lines>, <link>, <hatch>, <output>.

/// <camera projection eye target up fov height near far/>
void read_camera(ElementReader& r, Scene& scene) {
  read_settings(r, scene_settings(), scene, "camera");
  const Camera& cam = scene.camera;
  if (cam.eye == cam.target) r.fail("target", "must differ from eye");
  const glm::dvec3 view = glm::normalize(cam.target - cam.eye);
  if (glm::length(glm::cross(view, glm::normalize(cam.up))) < tol::kMinUpViewSine)
    r.fail("up", "must not be parallel to the view direction (target - eye)");
  if (cam.orthographic && r.has("fov")) r.fail("fov", "applies to a perspective camera only");
  if (!cam.orthographic && r.has("height")) r.fail("height", "applies to an orthographic camera only");
  if (cam.near_plane > 0.0 && cam.far_plane > 0.0 && cam.far_plane <= cam.near_plane)
    r.fail("far", "must be greater than near");
  if (const std::string problem = camera_problem(cam); !problem.empty()) r.fail(problem);
  scene.camera_given = true;
  no_children(r);
}

/// <light direction="x,y,z"/>: towards an infinite light.
void read_light(ElementReader& r, Scene& scene) {
  read_settings(r, scene_settings(), scene, "light");
  no_children(r);
}

/// <lines kinds="silhouette,border,crease" crease-angle="60" style…/>
void read_lines(ElementReader& r, Scene& scene) {
  read_settings(r, scene_settings(), scene, "lines");
  read_settings(r, style_choice_settings(), scene.line_styles, "");
  no_children(r);
}

/// <link mode="hybrid" angle="45" gap="2" merge-angle="1" absorb="1" smooth="0"/> (docs/pipeline.md)
void read_link(ElementReader& r, Scene& scene) {
  read_settings(r, scene_settings(), scene, "link");
  no_children(r);
}

/// <visibility id-raster="gl"/>: how the ID image is drawn.
void read_visibility(ElementReader& r, Scene& scene) {
  read_settings(r, scene_settings(), scene, "visibility");
  no_children(r);
}

/// <hatch enabled="true" density="1" min-length="4" steps="10" tolerance="24" wiggle="1"/>:
/// pen-and-ink hatching.
void read_hatch(ElementReader& r, Scene& scene) {
  read_settings(r, scene_settings(), scene, "hatch");
  no_children(r);
}

/// <file pattern="out/frame-####.svg"/> inside <output>.
void read_output_file(ElementReader& r, Scene& scene) {
  read_settings(r, scene_settings(), scene, "file");
  no_children(r);
}

const ElementTable<Scene> kOutputElements = {
    {"file", {read_output_file, true}},
};

/// <output size id-scale name formats> <file pattern/>… </output>
void read_output(ElementReader& r, Scene& scene) {
  read_settings(r, scene_settings(), scene, "output");
  if (r.has("formats") && !r.has("name")) r.fail("formats", "needs a 'name' to add the extensions to");
  read_children(r, kOutputElements, scene);
}

// ---------------------------------------------------------------------------------------
// <animation> and its keys.

/// Adds a key at rec.frame to a channel when the element has the attribute.
template <class T>
void add_key(ElementReader& r, const char* attr, int frame, const T& value, std::vector<Key<T>>& keys) {
  if (!r.has(attr)) return;
  for (const Key<T>& k : keys)
    if (k.frame == frame) r.fail(attr, "frame " + std::to_string(frame) + " is keyed twice");
  keys.push_back({frame, value});
}

/// <camera-key frame eye target up fov/>
void read_camera_key(ElementReader& r, Animation& a) {
  KeyRecord k;
  read_settings(r, key_settings(), k, "camera-key");
  add_key(r, "eye", k.frame, k.eye, a.eye);
  add_key(r, "target", k.frame, k.target, a.target);
  add_key(r, "up", k.frame, k.up, a.up);
  add_key(r, "fov", k.frame, k.fov, a.fov);
  if (!r.has("eye") && !r.has("target") && !r.has("up") && !r.has("fov"))
    r.fail("keys nothing: give eye, target, up or fov");
  no_children(r);
}

/// <light-key frame direction/>
void read_light_key(ElementReader& r, Animation& a) {
  KeyRecord k;
  read_settings(r, key_settings(), k, "light-key");
  if (!r.has("direction")) r.fail("missing required attribute 'direction'");
  add_key(r, "direction", k.frame, k.direction, a.light);
  no_children(r);
}

/// <mesh-key mesh frame translate rotate-axis rotate scale/>
void read_mesh_key(ElementReader& r, Animation& a) {
  KeyRecord k;
  read_settings(r, key_settings(), k, "mesh-key");
  if (r.has("rotate-axis") && !r.has("rotate")) r.fail("rotate-axis", "needs 'rotate', the angle");
  auto m = std::find_if(a.meshes.begin(), a.meshes.end(), [&](const MeshKeys& mk) { return mk.mesh == uint32_t(k.mesh); });
  if (m == a.meshes.end()) m = a.meshes.insert(a.meshes.end(), MeshKeys{uint32_t(k.mesh), {}, {}, {}});
  add_key(r, "translate", k.frame, k.translate, m->translate);
  add_key(r, "rotate", k.frame, Rotation{k.rotate_axis, k.rotate_deg}, m->rotate);
  add_key(r, "scale", k.frame, k.scale, m->scale);
  if (!r.has("translate") && !r.has("rotate") && !r.has("scale"))
    r.fail("keys nothing: give translate, rotate or scale");
  no_children(r);
}

const ElementTable<Animation> kAnimationElements = {
    {"camera-key", {read_camera_key, true}},
    {"light-key", {read_light_key, true}},
    {"mesh-key", {read_mesh_key, true}},
};

template <class T>
void sort_keys(std::vector<Key<T>>& keys) {
  std::sort(keys.begin(), keys.end(), [](const Key<T>& a, const Key<T>& b) { return a.frame < b.frame; });
}

/// <animation frames fps interpolation turntable orbit zoom light-turn> keys… </animation>
void read_animation(ElementReader& r, Scene& scene) {
  read_settings(r, scene_settings(), scene, "animation");
  Animation& a = scene.animation;
  read_children(r, kAnimationElements, a);
  for (auto* keys : {&a.eye, &a.target, &a.up, &a.light}) sort_keys(*keys);
  sort_keys(a.fov);
  for (MeshKeys& m : a.meshes) sort_keys(m.translate), sort_keys(m.rotate), sort_keys(m.scale);
  std::sort(a.meshes.begin(), a.meshes.end(), [](const MeshKeys& x, const MeshKeys& y) { return x.mesh < y.mesh; });
}

/// A file a style names, resolved against the scene file's folder (absolute paths stay).
void resolve_style_file(const Scene& scene, std::string& file) {
  if (!file.empty()) file = resolve_mesh_path(scene.source, file);
}

/// <style name preset …/> (docs/styles.md): a named style, from a preset (per kind) or the
/// plain line, with the attributes of style_settings() set for every kind.
void read_style(ElementReader& r, Scene& scene) {
  const std::string name = r.require("name");
  if (scene.styles.count(name)) r.fail("name", "style " + quote(name) + " is defined twice");
  KindStyles k = KindStyles::all(Style{});
  if (const std::optional<std::string> preset = r.take("preset")) {
    const auto& names = style_preset_names();
    if (std::find(names.begin(), names.end(), trim(*preset)) == names.end())
      r.fail("preset", "expected one of " + style_preset_list() + ", got " + quote(*preset));
    k = style_preset(trim(*preset));
  }
  for (Style* s : {&k.silhouette, &k.border, &k.crease, &k.hidden}) {
    s->name = name;
    read_settings(r, style_settings(), *s, "style");
    if (r.has("width")) s->width_mm = 0.0;  // a width in px replaces a preset's in mm
    if (r.has("wiggle-file")) resolve_style_file(scene, s->wiggle_file);
    if (r.has("texture")) resolve_style_file(scene, s->texture_file);
    load_style_files(*s);
  }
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
    {"visibility", {read_visibility, false}},
    {"output", {read_output, false}},
    {"style", {read_style, true}},
    {"hatch", {read_hatch, false}},
    {"animation", {read_animation, false}},
};

// ---------------------------------------------------------------------------------------
// The document.

/// The scene file's text, checked before it is parsed: within the size and element limits
/// (so that the parse is bounded too) and without character references to NUL ("&#0;",
/// which XML forbids and which would cut a value short).
SourceText checked_source(const std::string& path, std::string text) {
  if (text.size() > limits::kMaxSceneFileBytes)
    throw InputError(path, "the scene file holds " + std::to_string(text.size()) + " bytes, more than the limit of " +
                               std::to_string(limits::kMaxSceneFileBytes >> 20) + " MiB");
  SourceText src(path, std::move(text));
  const std::string& t = src.text;
  if (size_t(std::count(t.begin(), t.end(), '<')) > limits::kMaxSceneElements)
    throw InputError(path, "more than " + std::to_string(limits::kMaxSceneElements) +
                               " elements (counting every '<'), the limit of a scene file");
  for (size_t at = t.find("&#"); at != std::string::npos; at = t.find("&#", at + 2)) {
    size_t i = at + 2;
    const bool hex = i < t.size() && (t[i] == 'x' || t[i] == 'X');
    if (hex) ++i;
    const size_t digits = i;
    while (i < t.size() && t[i] == '0') ++i;
    if (i > digits && i < t.size() && t[i] == ';')
      throw InputError(path, "a character reference to NUL (" + t.substr(at, i + 1 - at) + "): XML allows none",
                       src.line_of(ptrdiff_t(at)));
  }
  return src;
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
  return parse_scene(path, read_input_file(path, limits::kMaxSceneFileBytes, "scene file"));
}

Scene parse_scene(const std::string& path, std::string text) {
  const SourceText src = checked_source(path, std::move(text));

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
                             ", got " + quote(*version));
  root.finish();

  Scene scene;
  scene.source = path;
  read_children(root, kSceneElements, scene);
  if (scene.meshes.empty()) root.fail("no <mesh>: a scene needs at least one");
  for (const MeshKeys& m : scene.animation.meshes)
    if (m.mesh >= scene.meshes.size())
      root.fail("<mesh-key mesh=\"" + std::to_string(m.mesh) + "\">: the scene has " +
                std::to_string(scene.meshes.size()) + " mesh(es), counted from 0");
  return scene;
}

bool is_scene_file(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  return ext == ".xml" || ext == ".scene";
}

}  // namespace inkline
