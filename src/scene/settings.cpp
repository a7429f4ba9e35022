#include "scene/settings.h"

#include "scene/paper.h"
#include "scene/resolve_page.h"

// The tables. A row is built by one of the typed builders below (number, whole, boolean,
// vec3, …) from its spelling (element, attribute, flag), its range or choices, unit and help,
// and the field it sets, given as a generic lambda `[](auto& s) -> auto& { return s.…; }`
// so that the same accessor reads a const T (show) and writes a T (set).

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/limits.h"
#include "scene/parse_text.h"

namespace inkline {
namespace {

using std::string;

constexpr double kInf = std::numeric_limits<double>::infinity();

[[noreturn]] void fail(const Complain& complain, const string& what) {
  complain(what);
  throw InternalError("inkline: a setting's complaint returned");  // Complain must throw
}

string join(const std::vector<string>& words, const string& sep, const string& last) {
  string out;
  for (size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? last : sep) + words[i];
  return out;
}

string quoted(const std::vector<string>& words) {
  std::vector<string> q;
  for (const string& w : words) q.push_back(quote(w));
  return join(q, ", ", ", ");
}

string with_unit(const string& unit) { return unit.empty() ? "" : " " + unit; }

double read_number(const string& text, const Complain& complain) {
  const std::optional<double> v = parse_double(trim(text));
  if (!v) fail(complain, quote(text) + " is not a finite number");
  return *v;
}

void check_range(double v, const Range& r, const string& unit, const Complain& complain) {
  if (!r.contains(v))
    fail(complain, "must be " + r.words() + with_unit(unit) + ", got " + format_number(v));
}

std::vector<double> read_numbers(const string& text, size_t n, const Complain& complain) {
  NumberList list = parse_numbers(text, n);
  if (!list.error.empty()) fail(complain, list.error);
  return std::move(list.values);
}

string show_vec3(const glm::dvec3& v) {
  return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
}

string show_bool(bool b) { return b ? "true" : "false"; }

// A row with the spelling, help and type filled in; the builders add set and show.
template <class T>
Setting<T> row(string element, string attribute, string flag, string group, SettingType type,
               string unit, string help) {
  Setting<T> s;
  s.element = std::move(element);
  s.attribute = std::move(attribute);
  s.flag = std::move(flag);
  s.group = std::move(group);
  s.type = type;
  s.unit = std::move(unit);
  s.help = std::move(help);
  return s;
}

// The spelling of a row: scene element and attribute, command-line flag, --help group.
struct Spelling {
  string element, attribute, flag, group;
};

template <class T, class F>
Setting<T> number(Spelling at, Range range, string unit, string help, F field) {
  Setting<T> s = row<T>(at.element, at.attribute, at.flag, at.group, SettingType::Number, unit, help);
  s.range = range;
  s.set = [field, range, unit](T& t, const string& text, const Complain& c) {
    const double v = read_number(text, c);
    check_range(v, range, unit, c);
    field(t) = v;
  };
  s.show = [field](const T& t) { return format_number(field(t)); };
  return s;
}

template <class T, class F>
Setting<T> whole(Spelling at, Range range, string unit, string help, F field) {
  Setting<T> s = row<T>(at.element, at.attribute, at.flag, at.group, SettingType::Whole, unit, help);
  s.range = range;
  s.set = [field, range, unit](T& t, const string& text, const Complain& c) {
    const double v = read_number(text, c);
    if (v != std::floor(v)) fail(c, "must be a whole number, got " + format_number(v));
    check_range(v, range, unit, c);
    field(t) = int(v);
  };
  s.show = [field](const T& t) { return format_number(double(field(t))); };
  return s;
}

template <class T, class F>
Setting<T> boolean(Spelling at, string help, F field) {
  Setting<T> s = row<T>(at.element, at.attribute, at.flag, at.group, SettingType::Bool, "", help);
  s.set = [field](T& t, const string& text, const Complain& c) {
    const string v = trim(text);
    if (v != "true" && v != "false") fail(c, "expected 'true' or 'false', got " + quote(text));
    field(t) = v == "true";
  };
  s.show = [field](const T& t) { return show_bool(field(t)); };
  return s;
}

template <class T, class F>
Setting<T> vec3(Spelling at, bool direction, string unit, string help, F field) {
  Setting<T> s = row<T>(at.element, at.attribute, at.flag, at.group,
                        direction ? SettingType::Direction : SettingType::Vec3, unit, help);
  s.set = [field, direction](T& t, const string& text, const Complain& c) {
    const std::vector<double> v = read_numbers(text, 3, c);
    const glm::dvec3 p(v[0], v[1], v[2]);
    if (direction && p == glm::dvec3(0.0)) fail(c, "a direction must not be zero");
    field(t) = p;
  };
  s.show = [field](const T& t) { return show_vec3(field(t)); };
  return s;
}

// A choice between words, stored as whatever `to` makes of the word; `from` names the value.
template <class T, class Get, class To, class From>
Setting<T> choice(Spelling at, std::vector<string> words, string help, Get field, To to, From from) {
  Setting<T> s = row<T>(at.element, at.attribute, at.flag, at.group, SettingType::Choice, "", help);
  s.choices = words;
  s.set = [field, to, words](T& t, const string& text, const Complain& c) {
    const string v = trim(text);
    if (std::find(words.begin(), words.end(), v) == words.end())
      fail(c, "expected one of " + quoted(words) + ", got " + quote(text));
    field(t) = to(v);
  };
  s.show = [field, from](const T& t) { return string(from(field(t))); };
  return s;
}

template <class T, class F>
Setting<T> text(Spelling at, SettingType type, string help, F field) {
  Setting<T> s = row<T>(at.element, at.attribute, at.flag, at.group, type, "", help);
  s.set = [field](T& t, const string& value, const Complain& c) {
    if (trim(value).empty()) fail(c, "must not be empty");
    field(t) = trim(value);
  };
  s.show = [field](const T& t) { return string(field(t)); };
  return s;
}

// A setting read by its element's reader (listed for the docs).
template <class T>
Setting<T> custom(Spelling at, SettingType type, std::vector<string> choices, string help,
                  string default_text) {
  Setting<T> s = row<T>(at.element, at.attribute, at.flag, at.group, type, "", help);
  s.choices = std::move(choices);
  s.custom = true;
  s.show = [default_text](const T&) { return default_text; };
  return s;
}

std::vector<string> edge_kind_words() { return {"silhouette", "border", "crease", "all", "none"}; }

// "A-B" or "A" into a frame range; complains otherwise.
FrameRange read_frames(const string& text, const Complain& c) {
  const string v = trim(text);
  const size_t dash = v.find('-', 1);  // not a leading minus
  const std::optional<int> a = parse_int(dash == string::npos ? v : v.substr(0, dash));
  const std::optional<int> b = dash == string::npos ? a : parse_int(v.substr(dash + 1));
  if (!a || !b || *a < 0 || *b > limits::kMaxFrameNumber)
    fail(c, "expected frames A-B or a frame A, whole numbers from 0 to " +
                std::to_string(limits::kMaxFrameNumber) + ", got " + quote(text));
  if (*b < *a) fail(c, "the last frame comes before the first: " + quote(text));
  return {*a, *b};
}

string show_frames(const FrameRange& r) {
  return r.first == r.last ? std::to_string(r.first) : std::to_string(r.first) + "-" + std::to_string(r.last);
}

// Groups of `inkline render --help`, in order.
const string kCamera = "Camera (override the scene)";
const string kLines = "Lines";
const string kStyle = "Style (docs/styles.md)";
const string kLinking = "Linking (docs/pipeline.md, \"Overlap correction and linking\")";
const string kHatching = "Hatching (docs/pipeline.md, \"Hatching\")";
const string kAnimation = "Animation (docs/scene-format.md, \"<animation>\")";
const string kOutput = "Output";

std::vector<Setting<Scene>> make_scene_settings() {
  using S = Scene;
  const Range degrees180{0.0, 180.0};
  const Range px1000{0.0, 1000.0};
  std::vector<Setting<S>> t;

  t.push_back(custom<S>({"inkline", "version", "", ""}, SettingType::Choice, {"1"},
                        "format version; any other value is an error", "1"));

  // <camera>. The command line's --eye, --target and --up make the camera given (no
  // automatic framing); --fov keeps the framing.
  t.push_back(choice<S>({"camera", "projection", "", kCamera}, {"perspective", "orthographic"},
                        "projection kind", [](auto& s) -> auto& { return s.camera.orthographic; },
                        [](const string& w) { return w == "orthographic"; },
                        [](bool ortho) { return ortho ? "orthographic" : "perspective"; }));
  for (auto [attr, flag, help, field] :
       {std::tuple{"eye", "--eye", "camera position", &Camera::eye},
        std::tuple{"target", "--target", "point looked at; must differ from the eye", &Camera::target}}) {
    Setting<S> s = vec3<S>({"camera", attr, flag, kCamera}, false, "world units", help,
                           [f = field](auto& sc) -> auto& { return sc.camera.*f; });
    auto set = s.set;
    s.set = [set](S& sc, const string& text, const Complain& c) { set(sc, text, c), sc.camera_given = true; };
    t.push_back(std::move(s));
  }
  {
    Setting<S> s = vec3<S>({"camera", "up", "--up", kCamera}, true, "",
                           "up direction; must not be parallel to the view direction (target − eye)",
                           [](auto& sc) -> auto& { return sc.camera.up; });
    auto set = s.set;
    s.set = [set](S& sc, const string& text, const Complain& c) { set(sc, text, c), sc.camera_given = true; };
    t.push_back(std::move(s));
  }
  t.push_back(choice<S>({"camera", "view", "--view", kCamera}, view_names(),
                        "a standard orthographic view of the whole scene, framed automatically: "
                        "front looks along +y at a z-up model (axes from --up: "
                        "docs/scene-format.md, \"Standard views\")",
                        [](auto& s) -> auto& { return s.view; }, [](const string& w) { return w; },
                        [](const string& w) { return w; }));
  t.push_back(number<S>({"camera", "fov", "--fov", kCamera}, Range{limits::kMinFovDeg, 180.0, false, true}, "degrees",
                        "perspective only: vertical field of view",
                        [](auto& s) -> auto& { return s.camera.fovy_deg; }));
  t.push_back(number<S>({"camera", "height", "", kCamera}, Range{0.0, kInf, true}, "world units",
                        "orthographic only: height of the view",
                        [](auto& s) -> auto& { return s.camera.ortho_height; }));
  t.push_back(number<S>({"camera", "near", "", kCamera}, Range{0.0, kInf}, "world units",
                        "near plane distance; 0 = automatic from the scene bounds",
                        [](auto& s) -> auto& { return s.camera.near_plane; }));
  t.push_back(number<S>({"camera", "far", "", kCamera}, Range{0.0, kInf}, "world units",
                        "far plane distance; 0 = automatic; when both are given, far > near",
                        [](auto& s) -> auto& { return s.camera.far_plane; }));
  {
    Setting<S> s = row<S>("output", "size", "--size", kCamera, SettingType::Size, "px", "output size");
    s.set = [](S& sc, const string& text, const Complain& c) {
      const string v = trim(text);
      const auto x = v.find('x');
      const std::optional<int> w = x == string::npos ? std::nullopt : parse_int(v.substr(0, x));
      const std::optional<int> h = x == string::npos ? std::nullopt : parse_int(v.substr(x + 1));
      if (!w || !h || *w < 1 || *h < 1 || *w > limits::kMaxImageSidePx || *h > limits::kMaxImageSidePx)
        fail(c, "expected WIDTHxHEIGHT in pixels, each from 1 to " +
                    std::to_string(limits::kMaxImageSidePx) + ", got " + quote(text));
      sc.camera.width = *w;
      sc.camera.height = *h;
    };
    s.show = [](const S& sc) { return std::to_string(sc.camera.width) + "x" + std::to_string(sc.camera.height); };
    t.push_back(std::move(s));
  }
  {
    Setting<S> s = row<S>("", "", "--fit", kCamera, SettingType::Bool, "",
                          "fit every mesh: bounding-box centre at the origin, largest side 1");
    s.set = [](S& sc, const string& text, const Complain& c) {
      if (trim(text) != "true" && trim(text) != "false") fail(c, "expected 'true' or 'false', got " + quote(text));
      if (trim(text) == "true")
        for (SceneMesh& m : sc.meshes) m.fit = true;
    };
    s.show = [](const S&) { return string(); };
    t.push_back(std::move(s));
  }

  // <light>
  {
    Setting<S> s = vec3<S>({"light", "direction", "--light", kHatching}, true, "",
                           "direction towards the infinite light of the tone image (world "
                           "space, need not be unit length)",
                           [](auto& sc) -> auto& { return sc.frame.light_dir; });
    s.required = true;
    t.push_back(std::move(s));
  }

  // <lines>
  {
    Setting<S> s = row<S>("lines", "kinds", "--lines", kLines, SettingType::List, "",
                          "the kinds of edges drawn: silhouette, border, crease, or all, or none");
    s.choices = edge_kind_words();
    s.set = [](S& sc, const string& text, const Complain& c) {
      std::string compact;  // "silhouette, border" -> "silhouette,border"
      for (const string& k : split_list(text)) compact += (compact.empty() ? "" : ",") + k;
      if (split_list(text).empty() || !parse_edge_kinds(compact, sc.frame.detect.kinds))
        fail(c, "expected a comma-separated list of " + join(edge_kind_words(), ", ", " or ") +
                    ", got " + quote(text));
    };
    s.show = [](const S& sc) { return to_string(sc.frame.detect.kinds); };
    t.push_back(std::move(s));
  }
  t.push_back(number<S>({"lines", "crease-angle", "--crease-angle", kLines}, degrees180, "degrees",
                        "an edge between two front faces is a crease when their normals differ "
                        "by more than this",
                        [](auto& s) -> auto& { return s.frame.detect.crease_angle_deg; }));
  t.push_back(boolean<S>({"lines", "hidden", "--hidden", kLines},
                         "also draw the occluded parts of the lines drawn (and of the sharp edges "
                         "between two back faces, when creases are drawn), dashed and thinner, in "
                         "a layer \"hidden\" under the visible lines; where one falls on a visible "
                         "line it is left out (docs/pipeline.md, \"Hidden lines\")",
                         [](auto& s) -> auto& { return s.frame.detect.hidden; }));
  t.push_back(choice<S>({"lines", "detect", "--detect", kLines}, {"brute", "random"},
                        "how silhouette edges are found each frame: brute tests every edge; random "
                        "(animations; hybrid paper §2) tests last frame's silhouette edges and a "
                        "random share of all edges and follows the contour from those found, so "
                        "it may miss a small loop none of them touches; a first frame tests every "
                        "edge, and borders and creases are found whole either way (docs/accuracy.md)",
                        [](auto& s) -> auto& { return s.frame.detect.method; },
                        [](const string& w) { return w == "random" ? DetectMethod::Random : DetectMethod::Brute; },
                        [](DetectMethod m) { return m == DetectMethod::Random ? "random" : "brute"; }));
  t.push_back(number<S>({"lines", "detect-fraction", "--detect-fraction", kLines}, Range{0.0, 1.0}, "",
                        "--detect random: the share of all edges tested at random each frame (more: "
                        "fewer silhouette loops missed, slower)",
                        [](auto& s) -> auto& { return s.frame.detect.random_fraction; }));
  t.push_back(number<S>({"output", "id-scale", "--id-scale", kLines},
                        Range{0.0, limits::kMaxIdScale, true, false}, "",
                        "ID reference image resolution ÷ output resolution (more: more accurate "
                        "visibility, slower); the ID image, id-scale × W by id-scale × H, must fit "
                        "the OpenGL's largest image side (16384 px with Debian 12's OSMesa; the "
                        "same with --id-raster cpu)",
                        [](auto& s) -> auto& { return s.frame.id_scale; }));
  t.push_back(number<S>({"output", "accuracy", "--accuracy", kLines}, px1000, "px",
                        "when > 0, choose the visibility (id-scale, or exact) for the scene: "
                        "the cheapest whose drawn lines are within this of exact, found by "
                        "probing the first frame against exact visibility on sample tiles; "
                        "overrides --visibility and --id-scale; below 0.1 always exact "
                        "(docs/accuracy.md)",
                        [](auto& s) -> auto& { return s.accuracy_px; }));
  t.push_back(choice<S>({"", "", "--visibility", kLines}, {"id", "exact"},
                        "id: the ID reference image; exact: object space, the reference of "
                        "docs/accuracy.md (slower, needs no OpenGL)",
                        [](auto& s) -> auto& { return s.frame.visibility_mode; },
                        [](const string& w) { return w == "exact" ? VisibilityMode::Exact : VisibilityMode::IdImage; },
                        [](VisibilityMode m) { return m == VisibilityMode::Exact ? "exact" : "id"; }));

  t.push_back(choice<S>({"visibility", "id-raster", "--id-raster", kLines}, {"gl", "cpu"},
                        "what draws the ID image: gl, OpenGL (OSMesa llvmpipe, the reference); "
                        "cpu, inkline's own rasterizer, with GL's rules and no OpenGL "
                        "(docs/performance.md)",
                        [](auto& s) -> auto& { return s.frame.visibility.id_raster; },
                        [](const string& w) { return w == "cpu" ? IdRaster::Cpu : IdRaster::Gl; },
                        [](IdRaster r) { return r == IdRaster::Cpu ? "cpu" : "gl"; }));

  // Style (the <style> definitions and choices have tables of their own).
  {
    Setting<S> s = choice<S>({"", "", "--style", kStyle}, style_preset_names(),
                             "draw every line with this preset style (default: the scene's "
                             "<style>s, or plain 1.5 px centerlines)",
                             [](auto& sc) -> auto& { return sc.style_preset; },
                             [](const string& w) { return w; }, [](const string& w) { return w; });
    t.push_back(std::move(s));
  }
  t.push_back(boolean<S>({"", "", "--clean-outlines", kStyle},
                         "make every outline polygon simple (CGAL Boolean operations), for "
                         "cutting plotters and print RIPs",
                         [](auto& s) -> auto& { return s.frame.style.clean_outlines; }));

  // <link>
  t.push_back(choice<S>({"link", "mode", "--linking", kLinking}, {"hybrid", "naive", "particles"},
                        "hybrid: overlap correction and CHECK-MATCH linking (with --visibility "
                        "exact: the segments chained as found, no end moved); naive: the straw man "
                        "(edges chained at mesh vertices, for comparison); particles: the ID "
                        "image's silhouette particles linked into strokes (Bourdev §6.4; needs "
                        "--visibility id)",
                        [](auto& s) -> auto& { return s.frame.link.mode; },
                        [](const string& w) { LinkMode m = LinkMode::Hybrid; parse_link_mode(w.c_str(), m); return m; },
                        [](LinkMode m) { return to_string(m); }));
  t.push_back(number<S>({"link", "angle", "--link-angle", kLinking}, degrees180, "degrees",
                        "θmax: segments at this angle or more are never linked",
                        [](auto& s) -> auto& { return s.frame.link.max_angle_deg; }));
  t.push_back(number<S>({"link", "gap", "--link-gap", kLinking}, px1000, "px",
                        "Dmax: largest distance between linked segment ends",
                        [](auto& s) -> auto& { return s.frame.link.max_gap_px; }));
  t.push_back(number<S>({"link", "merge-angle", "--merge-angle", kLinking}, degrees180, "degrees",
                        "adjacent overlapping segments closer to parallel than this are merged",
                        [](auto& s) -> auto& { return s.frame.link.merge_angle_deg; }));
  t.push_back(number<S>({"link", "absorb", "--absorb", kLinking}, px1000, "px",
                        "reach of the corrections: segments and paths lying wholly within this "
                        "of longer ones are dropped as parasites, and merges only join segments "
                        "within it of each other (at most one ID-image pixel); 0 keeps every "
                        "parasite and corrects as the paper does",
                        [](auto& s) -> auto& { return s.frame.link.absorb_px; }));
  t.push_back(number<S>({"link", "smooth", "--smooth", kLinking}, px1000, "px",
                        "when > 0, paths are drawn as cubic Béziers within this distance of "
                        "their polyline",
                        [](auto& s) -> auto& { return s.frame.link.smooth_px; }));
  t.push_back(boolean<S>({"link", "join-kinds", "--join-kinds", kLinking},
                         "let a path run on from one kind of line into another (a silhouette "
                         "into the crease it meets) as one stroke; off, each path holds one "
                         "kind, drawn in its kind's layer and style",
                         [](auto& s) -> auto& { return s.frame.link.join_kinds; }));
  t.push_back(boolean<S>({"", "", "--color-paths", kLinking},
                         "draw each path in its own colour, to see how segments were linked "
                         "(plain lines only; ignored with --style)",
                         [](auto& s) -> auto& { return s.frame.color_paths; }));

  // <hatch>
  t.push_back(boolean<S>({"hatch", "enabled", "--hatch", kHatching},
                         "shade the surfaces with pen strokes matching the Lambert tone",
                         [](auto& s) -> auto& { return s.frame.hatch.enabled; }));
  t.push_back(number<S>({"hatch", "density", "--hatch-density", kHatching},
                        Range{0.0, 100.0, true, false}, "",
                        "stroke density: below 1 sparser and lighter than the tone; from 1 up "
                        "the strokes match the tone",
                        [](auto& s) -> auto& { return s.frame.hatch.density; }));
  t.push_back(number<S>({"hatch", "min-length", "--hatch-min-length", kHatching}, px1000, "px",
                        "strokes shorter than this are dropped",
                        [](auto& s) -> auto& { return s.frame.hatch.min_length_px; }));
  t.push_back(whole<S>({"hatch", "steps", "--hatch-steps", kHatching}, Range{1.0, 10000.0}, "",
                       "1 px steps from the centre point along the stroke, each way",
                       [](auto& s) -> auto& { return s.frame.hatch.steps; }));
  t.push_back(number<S>({"hatch", "tolerance", "--hatch-tolerance", kHatching},
                        Range{0.0, 255.0, true, false}, "tone levels",
                        "stop when the largest remaining tone difference is below this",
                        [](auto& s) -> auto& { return s.frame.hatch.tolerance; }));
  t.push_back(number<S>({"hatch", "wiggle", "--hatch-wiggle", kHatching}, px1000, "px",
                        "displacement of the Bézier control points",
                        [](auto& s) -> auto& { return s.frame.hatch.wiggle_px; }));
  const Range frames{0.0, double(limits::kMaxFrameNumber)};
  t.push_back(whole<S>({"hatch", "lifetime", "--hatch-lifetime", kHatching}, frames, "frames",
                       "animations with coherence: a hatch stroke lives at least this many "
                       "frames after its first before it fades out and is replaced",
                       [](auto& s) -> auto& { return s.frame.hatch.min_lifetime; }));
  t.push_back(whole<S>({"hatch", "lifetime-spread", "--hatch-lifetime-spread", kHatching}, frames, "frames",
                       "plus up to this many more, drawn from its position, so that strokes do "
                       "not die together",
                       [](auto& s) -> auto& { return s.frame.hatch.lifetime_spread; }));
  t.push_back(choice<S>({"hatch", "fade", "--hatch-fade", kHatching}, {"width", "opacity", "off"},
                        "how a stroke being born or dying is drawn: thinner (the paper's; black "
                        "ink), lighter, or like the others",
                        [](auto& s) -> auto& { return s.frame.hatch.fade; },
                        [](const string& w) {
                          return w == "width" ? HatchFade::Width : w == "opacity" ? HatchFade::Opacity : HatchFade::Off;
                        },
                        [](HatchFade f) { return f == HatchFade::Width ? "width" : f == HatchFade::Opacity ? "opacity" : "off"; }));
  t.push_back(whole<S>({"hatch", "fade-frames", "--hatch-fade-frames", kHatching}, Range{0.0, 1000.0}, "frames",
                       "a stroke fades in over its first this many frames and out over its last",
                       [](auto& s) -> auto& { return s.frame.hatch.fade_frames; }));
  t.push_back(whole<S>({"hatch", "preroll", "--hatch-preroll", kHatching}, Range{0.0, 1000.0}, "frames",
                       "animations with coherence: this many frames before the timeline's first are "
                       "rendered unwritten, the motion run backwards, so that the strokes have "
                       "begun to settle by the first frame",
                       [](auto& s) -> auto& { return s.frame.hatch.preroll_frames; }));

  // <animation>: the timeline and the shorthands; --frames picks the frames rendered.
  {
    Setting<S> s = row<S>("animation", "frames", "--timeline", kAnimation, SettingType::Frames, "",
                          "the animation's timeline: its keys and shorthands run from the first "
                          "to the last frame (--frames picks the frames rendered from it)");
    s.set = [](S& sc, const string& text, const Complain& c) {
      sc.animation.frames = read_frames(text, c);
      sc.animation.has_frames = true;
    };
    s.show = [](const S& sc) { return sc.animation.has_frames ? show_frames(sc.animation.frames) : string(); };
    t.push_back(std::move(s));
  }
  {
    Setting<S> s = row<S>("", "", "--frames", kAnimation, SettingType::Frames, "",
                          "the frames rendered (default: the scene's animation, or one still); "
                          "without <animation frames> (--timeline), also the timeline of the "
                          "shorthands below");
    s.set = [](S& sc, const string& text, const Complain& c) {
      sc.render_frames = read_frames(text, c);
      sc.has_render_frames = true;
    };
    s.show = [](const S& sc) { return sc.has_render_frames ? show_frames(sc.render_frames) : string(); };
    t.push_back(std::move(s));
  }
  t.push_back(whole<S>({"", "", "--warmup", kAnimation}, Range{0.0, double(limits::kMaxFrameNumber)}, "frames",
                       "render up to this many frames before the first of --frames (within the "
                       "timeline) unwritten, so that the state carried from frame to frame (dash "
                       "phases, hatch strokes) is near an uninterrupted run's; from the "
                       "timeline's first frame on, equal to it (docs/distributed.md)",
                       [](auto& s) -> auto& { return s.warmup_frames; }));
  t.push_back(number<S>({"animation", "fps", "--fps", kAnimation}, Range{0.0, limits::kMaxFps, true, false},
                        "frames/s",
                        "frames per second of an animated SVG's playback, and the clock of a "
                        "procedural wave: frame k is at (k − first) / fps seconds",
                        [](auto& s) -> auto& { return s.animation.fps; }));
  t.push_back(choice<S>({"animation", "interpolation", "", kAnimation}, {"linear", "smooth"},
                        "how keys are joined: linear, or smooth (cubic Hermite with Catmull–Rom "
                        "tangents; rotations and directions by squad)",
                        [](auto& s) -> auto& { return s.animation.interpolation; },
                        [](const string& w) { return w == "linear" ? Interpolation::Linear : Interpolation::Smooth; },
                        [](Interpolation m) { return m == Interpolation::Linear ? "linear" : "smooth"; }));
  const Range turn{-36000.0, 36000.0};  // a hundred turns either way
  t.push_back(number<S>({"animation", "turntable", "--turntable", kAnimation}, turn, "degrees",
                        "every mesh turns by this over the timeline about the axis through the "
                        "camera's target along its up; frame k by DEG · (k − first) / N",
                        [](auto& s) -> auto& { return s.animation.turntable_deg; }));
  t.push_back(number<S>({"animation", "orbit", "--orbit", kAnimation}, turn, "degrees",
                        "the camera's eye and up turn about that axis by −DEG · (k − first) / N "
                        "(the same lines as --turntable DEG; the light stays)",
                        [](auto& s) -> auto& { return s.animation.orbit_deg; }));
  t.push_back(number<S>({"animation", "zoom", "--zoom", kAnimation}, Range{0.0, 1000.0, true, false}, "",
                        "the eye's distance to the target goes from 1 at the first frame to 1 / F "
                        "at the last, linearly",
                        [](auto& s) -> auto& { return s.animation.zoom; }));
  t.push_back(number<S>({"animation", "light-turn", "--light-turn", kAnimation}, turn, "degrees",
                        "the light turns about the up axis like a turntable",
                        [](auto& s) -> auto& { return s.animation.light_turn_deg; }));
  t.push_back(choice<S>({"animation", "coherence", "--coherence", kAnimation}, {"on", "off"},
                        "on: periodic strokes (dashes, wiggles) keep their phase from frame to "
                        "frame (silhouette particles, Bourdev) and hatch strokes stay on the "
                        "surface (pen-and-ink §4); off: each frame starts every stroke's pattern "
                        "anew, seeded by its first point, and places its hatching anew",
                        [](auto& s) -> auto& { return s.frame.particles.coherence; },
                        [](const string& w) { return w == "on"; },
                        [](bool on) { return on ? "on" : "off"; }));
  t.push_back(choice<S>({"animation", "phase-carry", "--phase-carry", kAnimation}, {"centres", "image", "edge"},
                        "coherent strokes: centres: each dash (each centre of the pattern) drawn "
                        "the frame before stays where it was on the nearest line, and new ones fill "
                        "the gaps (the spacing varies, not the dashes); image: each particle takes "
                        "the phase drawn nearest to it the frame before (the pattern holds still on "
                        "screen at one period); edge: the paper's, the phase stays on its mesh edge "
                        "(the pattern moves with the surface)",
                        [](auto& s) -> auto& { return s.frame.particles.carry; },
                        [](const string& w) {
                          return w == "edge" ? PhaseCarry::Edge : w == "image" ? PhaseCarry::Image : PhaseCarry::Centres;
                        },
                        [](PhaseCarry c) {
                          return c == PhaseCarry::Edge ? "edge" : c == PhaseCarry::Image ? "image" : "centres";
                        }));
  t.push_back(choice<S>({"animation", "stretching", "--stretching", kAnimation}, {"on", "off"},
                        "off: a periodic stroke keeps its period on screen (arc-length "
                        "coherence; with --phase-carry centres its dashes keep their length and "
                        "the gaps vary); on: its period stretches to keep its phases in place "
                        "(temporal coherence), returning to the style's at the elasticity's pace",
                        [](auto& s) -> auto& { return s.frame.particles.stretching; },
                        [](const string& w) { return w == "on"; },
                        [](bool on) { return on ? "on" : "off"; }));
  t.push_back(number<S>({"animation", "elasticity", "--elasticity", kAnimation}, Range{0.0, 1.0, false, true}, "",
                        "stretching strokes: the weight of arc-length against temporal "
                        "coherence each frame (0: the phases never move, near 1: the period "
                        "returns to the style's at once)",
                        [](auto& s) -> auto& { return s.frame.particles.elasticity; }));
  t.push_back(number<S>({"animation", "phase-settle", "--phase-settle", kAnimation}, Range{0.0, 1.0}, "",
                        "coherent strokes: each frame, a carried phase moves this share of the way "
                        "toward the pattern started at its path's beginning, so that a run started "
                        "later (--warmup) comes to agree with an uninterrupted one (0.3 within "
                        "12-48 frames, docs/distributed.md); 0: the phases never forget where the "
                        "run started. Above 0, --phase-carry centres carries as image does (held "
                        "centres never forget)",
                        [](auto& s) -> auto& { return s.frame.particles.settle; }));
  t.push_back(number<S>({"animation", "min-particle", "--min-particle", kAnimation}, px1000, "px",
                        "coherent periodic strokes: silhouette particles shorter than this are "
                        "not drawn (the paper's cure for parasite strokes; it also drops small "
                        "details)",
                        [](auto& s) -> auto& { return s.frame.particles.min_particle_px; }));
  t.push_back(boolean<S>({"output", "animate", "--animate", kAnimation},
                         "a sequence into one .svg (no ####) is one SVG that plays the frames in "
                         "turn, looping",
                         [](auto& s) -> auto& { return s.output.animate; }));
  t.push_back(boolean<S>({"", "", "--resume", kAnimation},
                         "frames whose files exist already are not rendered again (files are "
                         "written whole, so one that exists is complete)",
                         [](auto& s) -> auto& { return s.output.resume; }));

  // Plotter mode (src/plot/).
  t.push_back(boolean<S>({"output", "plotter", "--plotter", kOutput},
                         "re-lay the drawing for a pen plotter: centerlines only (outline styles "
                         "fall back to theirs), no fills, no opacity, collinear overlaps drawn "
                         "once, paths joined end to end and ordered for least pen-up travel, one "
                         "layer per pen (docs/pipeline.md, \"Plotter mode\")",
                         [](auto& s) -> auto& { return s.frame.plot.enabled; }));
  t.push_back(number<S>({"output", "plotter-join", "--plotter-join", kOutput}, Range{0.0, 10.0}, "mm",
                        "--plotter: path ends at most this far apart on paper are joined into one "
                        "pen-down path",
                        [](auto& s) -> auto& { return s.frame.plot.join_mm; }));

  // <output> name and formats, <file pattern> (the command line's -o replaces them).
  // <output page …>: the paper (docs/scene-format.md, "Paper and scale").
  {
    Setting<S> s = row<S>("output", "page", "--page", kOutput, SettingType::Paper, "",
                          "draw on this paper: the files say its size (SVG in mm or in, PDF in "
                          "points) and the drawing is fitted into it inside the margins, or drawn "
                          "at --scale");
    s.set = [](S& sc, const string& text, const Complain& c) {
      const std::optional<PaperSize> p = parse_paper(text);
      if (!p) fail(c, "expected a paper: " + join(paper_names(), ", ", ", ") + ", WxHmm or WxHin, got " + quote(text));
      sc.frame.page.name = trim(text);
      sc.frame.page.width_mm = p->width_mm, sc.frame.page.height_mm = p->height_mm;
      sc.frame.page.inches = p->inches;
    };
    s.show = [](const S& sc) { return sc.frame.page.name; };
    t.push_back(std::move(s));
  }
  t.push_back(boolean<S>({"output", "landscape", "--landscape", kOutput},
                         "turn the paper so that its longer side is across",
                         [](auto& s) -> auto& { return s.frame.page.landscape; }));
  {
    Setting<S> s = row<S>("output", "margin", "--margin", kOutput, SettingType::Length, "",
                          "with a page: the blank border on every side of the drawing");
    s.set = [](S& sc, const string& text, const Complain& c) {
      const std::optional<double> v = parse_length_mm(text);
      if (!v) fail(c, "expected a length such as 10mm, 1cm, 0.5in or 12pt, got " + quote(text));
      sc.frame.page.margin_mm = *v;
    };
    s.show = [](const S& sc) { return format_number(sc.frame.page.margin_mm) + "mm"; };
    t.push_back(std::move(s));
  }
  t.push_back(boolean<S>({"output", "fit-page", "--fit-page", kOutput},
                         "with a page: fit the drawing into the printable area (the default "
                         "with a page, unless --scale is given)",
                         [](auto& s) -> auto& { return s.frame.page.fit_page; }));
  t.push_back(choice<S>({"output", "units", "--units", kOutput}, unit_names(),
                        "with --scale: what one model unit is (the mesh keeps its size: no fit)",
                        [](auto& s) -> auto& { return s.frame.page.unit_mm; },
                        [](const string& w) { return *parse_unit_mm(w); },
                        [](double mm) -> string {
                          for (const string& w : unit_names())
                            if (*parse_unit_mm(w) == mm) return w;
                          return "";
                        }));
  {
    Setting<S> s = row<S>("output", "scale", "--scale", kOutput, SettingType::Scale, "",
                          "draw at this true scale, paper length : model length (1:2 draws a "
                          "100 mm part 50 mm long); needs --units and an orthographic camera "
                          "(--view)");
    s.set = [](S& sc, const string& text, const Complain& c) {
      const std::optional<double> v = parse_scale(text);
      if (!v) fail(c, "expected a scale A:B such as 1:2 (both greater than 0) or a number, got " + quote(text));
      sc.frame.page.scale = *v;
    };
    s.show = [](const S& sc) { return sc.frame.page.scale > 0.0 ? scale_text(sc.frame.page.scale) : string(); };
    t.push_back(std::move(s));
  }
  t.push_back(boolean<S>({"output", "sheet", "--sheet", kOutput},
                         "lay the front, top, right and iso views out on one page, the three "
                         "orthographic ones at one scale and aligned (--sheet-angle)",
                         [](auto& s) -> auto& { return s.sheet; }));
  t.push_back(choice<S>({"output", "sheet-angle", "--sheet-angle", kOutput}, {"first", "third"},
                        "--sheet: first-angle projection (ISO, Europe: the top view below the "
                        "front, the right view left of it) or third-angle (US: above, right of it)",
                        [](auto& s) -> auto& { return s.sheet_first_angle; },
                        [](const string& w) { return w == "first"; },
                        [](bool first) { return first ? "first" : "third"; }));
  for (auto [attr, flag, help, field] :
       {std::tuple{"title", "--title", "the document's title (SVG <title> and metadata, PDF Title; "
                                       "default: the input's file name)", &PageOptions::title},
        std::tuple{"description", "--description", "the document's description (SVG <desc> and "
                                                   "metadata, PDF Subject)", &PageOptions::description}}) {
    Setting<S> s = row<S>("output", attr, flag, kOutput, SettingType::Words, "", help);
    s.set = [f = field](S& sc, const string& text, const Complain& c) {
      if (!is_plain_text(text)) fail(c, "must be UTF-8 text without control characters");
      sc.frame.page.*f = trim(text);
    };
    s.show = [f = field](const S& sc) { return sc.frame.page.*f; };
    t.push_back(std::move(s));
  }
  t.push_back(boolean<S>({"", "", "--allow-outside", kOutput},
                         "let the scene file's outputs lie outside the current folder (-o may "
                         "name any path)",
                         [](auto& s) -> auto& { return s.output.allow_outside; }));
  t.push_back(text<S>({"output", "name", "", ""}, SettingType::Path,
                      "base name of the output files, without extension (relative to the "
                      "current directory)",
                      [](auto& s) -> auto& { return s.output.name; }));
  {
    Setting<S> s = row<S>("output", "formats", "", "", SettingType::List, "",
                          "one file name.FORMAT for each; needs name");
    s.choices = {"svg", "pdf", "png"};
    s.set = [choices = s.choices](S& sc, const string& text, const Complain& c) {
      const std::vector<string> list = split_list(text);
      if (list.empty()) fail(c, "must list at least one of " + join(choices, ", ", ", "));
      for (const string& f : list)
        if (std::find(choices.begin(), choices.end(), f) == choices.end())
          fail(c, "expected a comma-separated list of " + join(choices, ", ", " or ") + ", got " + quote(text));
      sc.output.formats = list;
    };
    s.show = [](const S& sc) { return join(sc.output.formats, ",", ","); };
    t.push_back(std::move(s));
  }
  {
    Setting<S> s = row<S>("file", "pattern", "", "", SettingType::Path, "",
                          "an output file; its extension (.svg, .pdf or .png, any case) chooses "
                          "the format, and a run of # stands for the frame number, zero-padded "
                          "to the run's length (relative to the current directory)");
    s.required = true;
    s.set = [](S& sc, const string& text, const Complain& c) {
      const string v = trim(text);
      if (v.empty()) fail(c, "must not be empty");
      const string ext = lower(v.substr(v.find_last_of('.') == string::npos ? v.size() : v.find_last_of('.')));
      if (ext != ".svg" && ext != ".pdf" && ext != ".png")
        fail(c, "the file extension must be .svg, .pdf or .png, got " + quote(v));
      sc.output.files.push_back(v);
    };
    s.show = [](const S&) { return string(); };
    t.push_back(std::move(s));
  }
  return t;
}

std::vector<Setting<SceneMesh>> make_mesh_settings() {
  using M = SceneMesh;
  std::vector<Setting<M>> t;
  t.push_back(text<M>({"mesh", "file", "", ""}, SettingType::Path,
                      "OFF, OBJ, PLY or STL file, relative to the scene file's folder; a mesh "
                      "has either a file or procedural",
                      [](auto& m) -> auto& { return m.file; }));
  t.push_back(choice<M>({"mesh", "procedural", "", ""}, {"wave"},
                        "a mesh made by inkline instead of a file: wave, a square of waves that "
                        "moves from frame to frame (its attributes: the next table)",
                        [](auto& m) -> auto& { return m.procedural; }, [](const string& w) { return w; },
                        [](const string& w) { return w; }));
  t.push_back(boolean<M>({"mesh", "fit", "", ""},
                         "first move the bounding-box centre to the origin and scale uniformly "
                         "so that the largest bounding-box side is 1",
                         [](auto& m) -> auto& { return m.fit; }));
  return t;
}

std::vector<Setting<SceneMesh>> make_wave_settings() {
  using M = SceneMesh;
  const Range length{0.0, 1e6, true, false};
  std::vector<Setting<M>> t;
  t.push_back(number<M>({"mesh", "size", "", ""}, length, "world units",
                        "side of the square, centred at the origin in the z = 0 plane",
                        [](auto& m) -> auto& { return m.wave.size; }));
  t.push_back(whole<M>({"mesh", "cells", "", ""}, Range{1.0, double(limits::kMaxWaveCells)}, "",
                       "grid cells along each side (2 · cells² triangles)",
                       [](auto& m) -> auto& { return m.wave.cells; }));
  t.push_back(number<M>({"mesh", "amplitude", "", ""}, Range{0.0, 1e6}, "world units",
                        "the main wave's amplitude, half its crest-to-trough height (the other "
                        "waves' are smaller)",
                        [](auto& m) -> auto& { return m.wave.amplitude; }));
  t.push_back(number<M>({"mesh", "wavelength", "", ""}, length, "world units",
                        "the main wave's length, crest to crest; at least 5 cells (5 · size / cells)",
                        [](auto& m) -> auto& { return m.wave.wavelength; }));
  t.push_back(number<M>({"mesh", "direction", "", ""}, Range{-360.0, 360.0}, "degrees",
                        "where the main wave travels in the xy plane: 0 = +x, 90 = +y "
                        "(counter-clockwise seen from +z)",
                        [](auto& m) -> auto& { return m.wave.direction_deg; }));
  t.push_back(whole<M>({"mesh", "waves", "", ""}, Range{1.0, 16.0}, "",
                       "how many waves: the main one and waves − 1 shorter ones (0.4 to 0.9 of "
                       "its length, amplitude in proportion to the length squared)",
                       [](auto& m) -> auto& { return m.wave.waves; }));
  t.push_back(number<M>({"mesh", "spread", "", ""}, Range{0.0, 90.0}, "degrees",
                        "the other waves travel within this of the main direction, either way",
                        [](auto& m) -> auto& { return m.wave.spread_deg; }));
  t.push_back(number<M>({"mesh", "period", "", ""}, length, "seconds",
                        "the main wave's period; the others' follow deep-water dispersion "
                        "(ω = sqrt(g·k)), so longer waves travel faster",
                        [](auto& m) -> auto& { return m.wave.period_s; }));
  t.push_back(whole<M>({"mesh", "seed", "", ""}, Range{0.0, 1e9}, "",
                       "picks the other waves' lengths, directions and phases",
                       [](auto& m) -> auto& { return m.wave.seed; }));
  return t;
}

std::vector<Setting<StyleChoice>> make_style_choice_settings() {
  using C = StyleChoice;
  std::vector<Setting<C>> t;
  t.push_back(text<C>({"", "style", "", ""}, SettingType::Text,
                      "a `<style>` or preset for every kind of line", [](auto& c) -> auto& { return c.all; }));
  t.push_back(text<C>({"", "silhouette-style", "", ""}, SettingType::Text,
                      "a `<style>` or preset for silhouettes (wins over `style`)",
                      [](auto& c) -> auto& { return c.silhouette; }));
  t.push_back(text<C>({"", "border-style", "", ""}, SettingType::Text,
                      "a `<style>` or preset for borders (wins over `style`)",
                      [](auto& c) -> auto& { return c.border; }));
  t.push_back(text<C>({"", "crease-style", "", ""}, SettingType::Text,
                      "a `<style>` or preset for creases (wins over `style`)",
                      [](auto& c) -> auto& { return c.crease; }));
  t.push_back(text<C>({"", "hidden-style", "", ""}, SettingType::Text,
                      "a `<style>` or preset for hidden lines (`--hidden`; wins over `style`): "
                      "its width and colour, dashed",
                      [](auto& c) -> auto& { return c.hidden; }));
  return t;
}

std::vector<Setting<KeyRecord>> make_key_settings() {
  using K = KeyRecord;
  std::vector<Setting<K>> t;
  auto key_frame = [](const string& element) {
    Setting<K> s = whole<K>({element, "frame", "", ""}, Range{0.0, double(limits::kMaxFrameNumber)}, "",
                            "the frame this key holds", [](auto& k) -> auto& { return k.frame; });
    s.required = true;
    s.show = [](const K&) { return string(); };
    return s;
  };
  // The channels a key sets: shown as "—" (a key without the attribute leaves the channel).
  auto channel = [](Setting<K> s) {
    s.show = [](const K&) { return string(); };
    return s;
  };
  t.push_back(key_frame("camera-key"));
  t.push_back(channel(vec3<K>({"camera-key", "eye", "", ""}, false, "world units", "the camera's position",
                              [](auto& k) -> auto& { return k.eye; })));
  t.push_back(channel(vec3<K>({"camera-key", "target", "", ""}, false, "world units", "the point looked at",
                              [](auto& k) -> auto& { return k.target; })));
  t.push_back(channel(vec3<K>({"camera-key", "up", "", ""}, true, "", "the up direction (turns as a rotation)",
                              [](auto& k) -> auto& { return k.up; })));
  t.push_back(channel(number<K>({"camera-key", "fov", "", ""}, Range{limits::kMinFovDeg, 180.0, false, true}, "degrees",
                                "vertical field of view", [](auto& k) -> auto& { return k.fov; })));
  t.push_back(key_frame("light-key"));
  t.push_back(channel(vec3<K>({"light-key", "direction", "", ""}, true, "",
                              "towards the light (turns as a rotation)", [](auto& k) -> auto& { return k.direction; })));
  t.push_back(key_frame("mesh-key"));
  {
    Setting<K> s = whole<K>({"mesh-key", "mesh", "", ""}, Range{0.0, 65535.0}, "",
                            "which <mesh>, counted from 0 in the order of the scene file",
                            [](auto& k) -> auto& { return k.mesh; });
    s.show = [](const K&) { return string("0"); };
    t.push_back(std::move(s));
  }
  t.push_back(channel(vec3<K>({"mesh-key", "translate", "", ""}, false, "world units",
                              "the mesh moved by this (after its own transform)",
                              [](auto& k) -> auto& { return k.translate; })));
  t.push_back(vec3<K>({"mesh-key", "rotate-axis", "", ""}, true, "",
                      "the axis of rotate, through the world origin", [](auto& k) -> auto& { return k.rotate_axis; }));
  t.push_back(channel(number<K>({"mesh-key", "rotate", "", ""}, Range{-36000.0, 36000.0}, "degrees",
                                "the mesh turned by this about rotate-axis (right-handed)",
                                [](auto& k) -> auto& { return k.rotate_deg; })));
  {
    Setting<K> s = row<K>("mesh-key", "scale", "", "", SettingType::Vec3, "",
                          "the mesh scaled by this about the world origin: one factor, or three");
    s.set = [](K& k, const string& text, const Complain& c) {
      const std::vector<double> v = read_numbers(text, 0, c);
      if (v.size() != 1 && v.size() != 3) fail(c, "expected 1 or 3 numbers, got " + quote(text));
      const glm::dvec3 f = v.size() == 1 ? glm::dvec3(v[0]) : glm::dvec3(v[0], v[1], v[2]);
      if (!(f.x > 0.0 && f.y > 0.0 && f.z > 0.0)) fail(c, "scale factors must be positive, got " + quote(text));
      k.scale = f;
    };
    s.show = [](const K&) { return string(); };
    t.push_back(std::move(s));
  }
  return t;
}

std::vector<Setting<Style>> make_style_settings() {
  using St = Style;
  std::vector<Setting<St>> t;
  t.push_back(custom<St>({"style", "name", "", ""}, SettingType::Text, {},
                         "the name `<lines>` and `<mesh>` choose it by (required)", ""));
  t.push_back(custom<St>({"style", "preset", "", ""}, SettingType::Choice, style_preset_names(),
                         "start from this preset, per kind (default: the plain line)", ""));
  t.push_back(choice<St>({"style", "mode", "", ""}, {"outline", "centerline"},
                         "outline: a filled polygon of varying width; centerline: a constant pen",
                         [](auto& s) -> auto& { return s.mode; },
                         [](const string& w) { return w == "outline" ? StrokeMode::Outline : StrokeMode::Centerline; },
                         [](StrokeMode m) { return m == StrokeMode::Outline ? "outline" : "centerline"; }));
  t.push_back(number<St>({"style", "width", "", ""}, Range{0.0, kInf, true}, "px", "nominal width",
                         [](auto& s) -> auto& { return s.width_px; }));
  {
    Setting<St> s = row<St>("style", "color", "", "", SettingType::Color, "", "colour and opacity");
    s.set = [](St& st, const string& text, const Complain& c) {
      const std::vector<string> pieces = split_list(text);
      if (pieces.size() != 3 && pieces.size() != 4) fail(c, "expected R,G,B or R,G,B,A from 0 to 1");
      const std::vector<double> v = read_numbers(text, pieces.size(), c);
      for (double x : v)
        if (x < 0.0 || x > 1.0) fail(c, "components must be from 0 to 1");
      st.color = {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0};
    };
    s.show = [](const St& st) {
      return format_number(st.color.r) + "," + format_number(st.color.g) + "," +
             format_number(st.color.b) + "," + format_number(st.color.a);
    };
    t.push_back(std::move(s));
  }
  t.push_back(choice<St>({"style", "taper", "", ""}, {"none", "inside", "extend"},
                         "inside: widths fall to 0 over taper-length inside each end; extend: "
                         "rounded ends added beyond them",
                         [](auto& s) -> auto& { return s.taper; },
                         [](const string& w) { return w == "inside" ? TaperMode::Inside : w == "extend" ? TaperMode::Extend : TaperMode::None; },
                         [](TaperMode m) { return m == TaperMode::Inside ? "inside" : m == TaperMode::Extend ? "extend" : "none"; }));
  t.push_back(number<St>({"style", "taper-length", "", ""}, Range{0.0, kInf}, "px",
                         "length of the taper", [](auto& s) -> auto& { return s.taper_length_px; }));
  t.push_back(choice<St>({"style", "flare", "", ""}, {"none", "forward", "symmetric"},
                         "flare sqrt(1 − t²): forward from the first vertex, or symmetric (thin at both ends)",
                         [](auto& s) -> auto& { return s.flare; },
                         [](const string& w) { return w == "forward" ? FlareMode::Forward : w == "symmetric" ? FlareMode::Symmetric : FlareMode::None; },
                         [](FlareMode m) { return m == FlareMode::Forward ? "forward" : m == FlareMode::Symmetric ? "symmetric" : "none"; }));
  t.push_back(number<St>({"style", "wiggle-amplitude", "", ""}, Range{0.0, kInf}, "px",
                         "the centerline moves along its normal by up to this",
                         [](auto& s) -> auto& { return s.wiggle_amplitude_px; }));
  t.push_back(number<St>({"style", "wiggle-period", "", ""}, Range{0.0, kInf, true}, "px",
                         "arc length of one period of the wiggle",
                         [](auto& s) -> auto& { return s.wiggle_period_px; }));
  t.push_back(number<St>({"style", "wiggle-width", "", ""}, Range{0.0, 1.0}, "",
                         "the width varies by ± this fraction with the wiggle",
                         [](auto& s) -> auto& { return s.wiggle_width; }));
  {
    Setting<St> s = text<St>({"style", "wiggle-file", "", ""}, SettingType::Path,
                             "wiggle pattern file (see \"File formats\"), relative to the scene "
                             "file; default: seeded harmonics",
                             [](auto& st) -> auto& { return st.wiggle_file; });
    auto set = s.set;
    s.set = [set](St& st, const string& text, const Complain& c) { set(st, text, c), st.wiggle_pattern.clear(); };
    t.push_back(std::move(s));
  }
  {
    Setting<St> s = number<St>({"style", "dash-period", "", ""}, Range{0.0, kInf}, "px",
                               "dashes: one every this much arc length (0: a solid line; else at "
                               "least " + format_number(limits::kMinDashPeriodPx) + " px); their "
                               "phase is carried from frame to frame in a sequence",
                               [](auto& st) -> auto& { return st.dash_period_px; });
    auto set = s.set;
    s.set = [set](St& st, const string& text, const Complain& c) {
      set(st, text, c);
      if (st.dash_period_px > 0.0 && st.dash_period_px < limits::kMinDashPeriodPx)
        fail(c, "must be 0 or at least " + format_number(limits::kMinDashPeriodPx) + " px, got " +
                    format_number(st.dash_period_px));
    };
    t.push_back(std::move(s));
  }
  t.push_back(number<St>({"style", "dash-on", "", ""}, Range{0.0, 1.0, true, true}, "",
                         "share of each dash period that is drawn",
                         [](auto& s) -> auto& { return s.dash_on; }));
  t.push_back(number<St>({"style", "alpha-fade", "", ""}, Range{0.0, 1.0}, "",
                         "opacity falls along the stroke from 1 to 1 − this",
                         [](auto& s) -> auto& { return s.alpha_fade; }));
  {
    Setting<St> s = text<St>({"style", "texture", "", ""}, SettingType::Path,
                             "alpha profile along the stroke (see \"File formats\"), relative to "
                             "the scene file",
                             [](auto& st) -> auto& { return st.texture_file; });
    auto set = s.set;
    s.set = [set](St& st, const string& text, const Complain& c) { set(st, text, c), st.texture_alpha.clear(); };
    t.push_back(std::move(s));
  }
  t.push_back(number<St>({"style", "texture-period", "", ""}, Range{0.0, kInf}, "px",
                         "0: the texture is stretched over the whole stroke; else it repeats "
                         "every this much arc length, its phase carried from frame to frame in a "
                         "sequence",
                         [](auto& s) -> auto& { return s.texture_period_px; }));
  t.push_back(number<St>({"style", "depth-cue", "", ""}, Range{0.0, 1.0}, "",
                         "S of the depth cue: wider in front (1 + S), thinner behind (1 − S)",
                         [](auto& s) -> auto& { return s.depth_cue; }));
  t.push_back(boolean<St>({"style", "distance-cue", "", ""},
                          "wider as the mesh comes nearer than in the first frame (sqrt of the scale)",
                          [](auto& s) -> auto& { return s.distance_cue; }));
  t.push_back(number<St>({"style", "max-spacing", "", ""}, Range{0.0, kInf, true}, "px",
                         "vertices at most this far apart when an operation resamples the stroke",
                         [](auto& s) -> auto& { return s.max_spacing_px; }));
  t.push_back(number<St>({"style", "miter-limit", "", ""}, Range{1.0, kInf}, "",
                         "largest rib scale at a corner", [](auto& s) -> auto& { return s.miter_limit; }));
  return t;
}

template <class T>
void add_rows(std::vector<SettingRow>& rows, const std::vector<Setting<T>>& table,
              const std::string& element, bool any_element = false) {
  const T defaults{};
  for (const Setting<T>& s : table) {
    if (s.attribute.empty() || (!any_element && s.element != element)) continue;
    SettingRow r;
    r.attribute = "`" + s.attribute + "`";
    r.type = type_text(s.type, s.range, s.choices);
    const std::string d = s.show ? s.show(defaults) : "";
    r.default_text = s.required && d.empty() ? "*required*" : d.empty() ? "—" : "`" + d + "`";
    r.meaning = s.help + (s.unit.empty() ? "" : " [" + s.unit + "]");
    if (s.required && r.default_text != "*required*")
      r.meaning += "; required when the element is given";
    rows.push_back(std::move(r));
  }
}

}  // namespace

bool Range::contains(double v) const {
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Range::words() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    if (lo_open && hi_open) return "between " + format_number(lo) + " and " + format_number(hi) + " (exclusive)";
    if (!lo_open && !hi_open) return "from " + format_number(lo) + " to " + format_number(hi);
    return string(lo_open ? "greater than " : "at least ") + format_number(lo) +
           (hi_open ? " and less than " : " and at most ") + format_number(hi);
  }
  if (has_lo) return string(lo_open ? "greater than " : "at least ") + format_number(lo);
  if (has_hi) return string(hi_open ? "less than " : "at most ") + format_number(hi);
  return "a finite number";
}

std::string Range::interval() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
  if (has_lo) return string(lo_open ? "> " : "≥ ") + format_number(lo);
  if (has_hi) return string(hi_open ? "< " : "≤ ") + format_number(hi);
  return "";
}

std::string type_text(SettingType type, const Range& range, const std::vector<std::string>& choices) {
  auto ticked = [&] {
    std::vector<string> q;
    for (const string& c : choices) q.push_back("`" + c + "`");
    return q;
  };
  const string in = range.interval().empty() ? ""
                    : range.interval()[0] == '(' || range.interval()[0] == '[' ? " in " + range.interval()
                                                                               : " " + range.interval();
  switch (type) {
    case SettingType::Number: return "number" + in;
    case SettingType::Whole: return "whole number" + in;
    case SettingType::Bool: return "`true` or `false`";
    case SettingType::Vec3: return "vec3";
    case SettingType::Direction: return "non-zero vec3";
    case SettingType::Size: return "`WxH`";
    case SettingType::Choice: return join(ticked(), ", ", " or ");
    case SettingType::List: return "list of " + join(ticked(), ", ", ", ");
    case SettingType::Color: return "`R,G,B` or `R,G,B,A`";
    case SettingType::Frames: return "`A-B` or `A`";
    case SettingType::Text: return "name";
    case SettingType::Path: return "path";
    case SettingType::Paper: return "`A3`, `A4`, `A5`, `letter`, `tabloid`, `WxHmm` or `WxHin`";
    case SettingType::Length: return "length (`10mm`, `1cm`, `0.5in`, `12pt`)";
    case SettingType::Scale: return "`A:B` or number > 0";
    case SettingType::Words: return "text";
  }
  return "";
}

std::string value_placeholder(SettingType type, const std::string& unit) {
  switch (type) {
    case SettingType::Bool: return "";
    case SettingType::Vec3:
    case SettingType::Direction: return "X,Y,Z";
    case SettingType::Size: return "WxH";
    case SettingType::Choice: return "MODE";
    case SettingType::List: return "LIST";
    case SettingType::Whole: return "N";
    case SettingType::Color: return "R,G,B";
    case SettingType::Frames: return "A-B";
    case SettingType::Text: return "NAME";
    case SettingType::Path: return "FILE";
    case SettingType::Paper: return "PAPER";
    case SettingType::Length: return "LEN";
    case SettingType::Scale: return "A:B";
    case SettingType::Words: return "TEXT";
    case SettingType::Number: return unit == "degrees" ? "DEG" : unit == "px" ? "PX" : "X";
  }
  return "";
}

const std::vector<Setting<Scene>>& scene_settings() {
  static const std::vector<Setting<Scene>> table = make_scene_settings();
  return table;
}
const std::vector<Setting<SceneMesh>>& mesh_settings() {
  static const std::vector<Setting<SceneMesh>> table = make_mesh_settings();
  return table;
}
const std::vector<Setting<SceneMesh>>& wave_settings() {
  static const std::vector<Setting<SceneMesh>> table = make_wave_settings();
  return table;
}
const std::vector<Setting<StyleChoice>>& style_choice_settings() {
  static const std::vector<Setting<StyleChoice>> table = make_style_choice_settings();
  return table;
}
const std::vector<Setting<Style>>& style_settings() {
  static const std::vector<Setting<Style>> table = make_style_settings();
  return table;
}

const std::vector<std::string>& help_groups() {
  static const std::vector<std::string> groups = {kCamera, kLines, kStyle, kLinking, kHatching, kAnimation, kOutput};
  return groups;
}

const std::vector<Setting<KeyRecord>>& key_settings() {
  static const std::vector<Setting<KeyRecord>> table = make_key_settings();
  return table;
}

const Setting<Scene>* find_flag(const std::string& flag) {
  for (const Setting<Scene>& s : scene_settings())
    if (!s.flag.empty() && s.flag == flag) return &s;
  return nullptr;
}

std::string markdown_table(const std::vector<SettingRow>& rows) {
  string out = "| attribute | type | default | meaning |\n|---|---|---|---|\n";
  for (const SettingRow& r : rows)
    out += "| " + r.attribute + " | " + r.type + " | " + r.default_text + " | " + r.meaning + " |\n";
  return out;
}

const std::vector<std::string>& documented_elements() {
  static const std::vector<std::string> elements = {"inkline", "mesh", "wave", "camera", "light", "lines",
                                                    "link", "visibility", "output", "file", "hatch", "animation",
                                                    "camera-key", "light-key", "mesh-key", "style",
                                                    "style-choice"};
  return elements;
}

std::vector<SettingRow> element_rows(const std::string& element) {
  std::vector<SettingRow> rows;
  if (element == "mesh") {
    add_rows(rows, mesh_settings(), "mesh");
  } else if (element == "wave") {  // <mesh procedural="wave">'s own attributes
    add_rows(rows, wave_settings(), "mesh");
  } else if (element == "style") {
    add_rows(rows, style_settings(), "style");
  } else if (element == "camera-key" || element == "light-key" || element == "mesh-key") {
    add_rows(rows, key_settings(), element);
  } else if (element == "style-choice") {
    add_rows(rows, style_choice_settings(), "", true);
  } else {
    add_rows(rows, scene_settings(), element);
  }
  if (rows.empty()) throw InternalError("inkline: no settings of element <" + element + ">");
  return rows;
}

}  // namespace inkline
