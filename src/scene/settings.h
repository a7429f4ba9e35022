#pragma once
// Every setting a user can give inkline, defined once (docs/design.md, "Settings"): its
// scene-file element and attribute, its command-line flag, type, range, unit, help text and
// the field it sets. The scene reader (load_scene.cpp), the command line (cli/options.cpp),
// `inkline render --help`, `inkline settings` and the attribute tables of
// docs/scene-format.md and docs/styles.md all come from these tables (a test checks the
// docs against them). Defaults are not written here a second time: they are those of the
// option structs (src/options/), shown by reading each setting's field of a
// default-constructed Scene, SceneMesh, StyleChoice or Style.
//
// Adding a setting: the field (with its default) in its options struct, one row in
// settings.cpp, and the stage that reads it.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "options/style.h"
#include "scene/scene.h"

namespace inkline {

enum class SettingType {
  Number,     // a finite decimal number in `range`
  Whole,      // a whole number in `range`
  Bool,       // scene file: true | false; command line: a switch that sets it true
  Vec3,       // three numbers "x,y,z" (or separated by whitespace)
  Direction,  // a Vec3 that is not zero
  Size,       // "WxH": whole numbers from 1 to limits::kMaxImageSidePx [px]
  Choice,     // one of `choices`
  List,       // a comma-separated list of `choices` ("silhouette,crease", "svg,pdf")
  Color,      // "R,G,B" or "R,G,B,A", each from 0 to 1
  Frames,     // "A-B" (frames A to B, inclusive) or "A", whole numbers from 0 to limits::kMaxFrameNumber
  Text,       // any text that is not blank: a name
  Path,       // a file (relative paths: see the setting's help)
  Paper,      // a paper size: A3, A4, A5, letter, tabloid, WxHmm or WxHin
  Length,     // a length on paper with its unit: 10mm, 1cm, 0.5in, 12pt (a bare number: mm)
  Scale,      // a drawing scale A:B (paper : true length) or a number
  Words,      // any text: a title
};

/// The allowed values of a Number or Whole setting.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  bool contains(double v) const;
  /// As a message says it: "from 0 to 180", "between 0 and 180 (exclusive)", "greater than 0
  /// and at most 100", "at least 1", "greater than 0".
  std::string words() const;
  /// As the docs write it: "[0, 180]", "(0, 180)", "(0, 100]", "≥ 1", "> 0" ("" for any).
  std::string interval() const;
};

/// Reports a bad value for the setting being read: throws an InputError naming the
/// attribute (with the file and line) or the option. Never returns.
using Complain = std::function<void(const std::string& what)>;

template <class T>
struct Setting {
  std::string element;    // scene-file element, "camera"; empty: command line only
  std::string attribute;  // its attribute, "fov"
  std::string flag;       // command-line flag, "--fov"; empty: scene file only
  std::string group;      // section of `inkline render --help` (flags only)
  SettingType type = SettingType::Number;
  Range range;                       // Number, Whole
  std::vector<std::string> choices;  // Choice
  std::string unit;       // "degrees", "px", "world units", "tone levels"; empty for none
  std::string help;       // what it does, one sentence without the final stop
  bool required = false;  // its element, when given, must have the attribute
  /// Read by its element's reader itself (it chooses rather than sets, e.g. <style name>);
  /// listed here so that the docs show it. set is empty.
  bool custom = false;
  /// Parses text (trimmed) as the type and range say and stores it in t; complains otherwise.
  std::function<void(T& t, const std::string& text, const Complain& complain)> set;
  /// The field's value in t as text ("35", "2.5,-2.5,1.8", "true"); for a default T, the
  /// default ("" when there is none to show).
  std::function<std::string(const T& t)> show;

  /// "camera.fov" (element.attribute), the flag of a command-line-only setting, or the
  /// attribute of one that belongs to several elements (the style choices).
  std::string name() const {
    return !element.empty() ? element + "." + attribute : !flag.empty() ? flag : attribute;
  }
};

/// The settings of a Scene: the attributes of <camera>, <light>, <lines>, <link>, <output>
/// and <hatch>, and the command line's own (--visibility, --style, --fit, …), in the order
/// `inkline render --help` lists them.
const std::vector<Setting<Scene>>& scene_settings();
/// The attributes of <mesh> (its style choices are style_choice_settings()).
const std::vector<Setting<SceneMesh>>& mesh_settings();
/// The attributes of <mesh procedural="wave"> (SceneMesh::wave), read only from such a mesh
/// (documented as the element "wave").
const std::vector<Setting<SceneMesh>>& wave_settings();
/// The style choice attributes of <lines> and <mesh>: style, silhouette-style, border-style,
/// crease-style (element empty: they belong to either).
const std::vector<Setting<StyleChoice>>& style_choice_settings();
/// The attributes of <style> that set a Style, each applied to all three kinds (name and
/// preset are read apart: they choose the style rather than set it).
const std::vector<Setting<Style>>& style_settings();

/// A keyframe element inside <animation> (<camera-key>, <light-key>, <mesh-key>) as read:
/// its frame and the values of the channels it names. Which channels it sets is which
/// attributes it has; the reader makes the keys (options/animation.h).
struct KeyRecord {
  int frame = 0;
  glm::dvec3 eye{0.0}, target{0.0}, up{0.0, 0.0, 1.0};
  double fov = 35.0;
  glm::dvec3 direction{0.0, 0.0, 1.0};
  int mesh = 0;
  glm::dvec3 translate{0.0}, rotate_axis{0.0, 0.0, 1.0};
  double rotate_deg = 0.0;
  glm::dvec3 scale{1.0};
};
const std::vector<Setting<KeyRecord>>& key_settings();

/// The sections of `inkline render --help`, in order (Setting::group).
const std::vector<std::string>& help_groups();

/// The scene setting a command-line flag names, or null.
const Setting<Scene>* find_flag(const std::string& flag);

/// The type as the docs write it: "number in (0, 180)", "vec3", "`hybrid` or `naive`".
std::string type_text(SettingType type, const Range& range, const std::vector<std::string>& choices);

/// The placeholder of a flag's value in --help: "DEG", "PX", "X,Y,Z", "WxH", "MODE", …
/// (empty for a switch).
std::string value_placeholder(SettingType type, const std::string& unit);

/// The Markdown table of the attributes `rows` describe, as docs/scene-format.md and
/// docs/styles.md print them: | attribute | type | default | meaning |.
struct SettingRow {
  std::string attribute, type, default_text, meaning;
};
std::string markdown_table(const std::vector<SettingRow>& rows);

/// The rows of one element's attributes ("camera", "mesh", "wave", "style", "style-choice", …).
/// Throws InternalError for an element no table has.
std::vector<SettingRow> element_rows(const std::string& element);
/// The elements element_rows() knows, in docs order.
const std::vector<std::string>& documented_elements();

}  // namespace inkline
