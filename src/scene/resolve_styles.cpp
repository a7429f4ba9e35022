#include "scene/resolve_styles.h"

#include <algorithm>

#include "core/errors.h"

namespace inkline {
namespace {

// The styles a choice names; attribute: the choice's attribute, for the message.
const KindStyles& named(const Scene& scene, const std::string& name, const char* attribute) {
  if (const auto it = scene.styles.find(name); it != scene.styles.end()) return it->second;
  static std::map<std::string, KindStyles> presets;
  const auto& names = style_preset_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw InputError(scene.source, "'" + std::string(attribute) + "' names an unknown style '" + name +
                                       "' (define it with <style name=…> or use a preset: " +
                                       style_preset_list() + ")");
  auto [it, fresh] = presets.try_emplace(name);
  if (fresh) it->second = style_preset(name);
  return it->second;
}

// A choice for the visible lines: it turns the stylize stage on.
bool any_choice(const StyleChoice& c) {
  return !c.all.empty() || !c.silhouette.empty() || !c.border.empty() || !c.crease.empty();
}

// The styles of `choice` laid over `base`.
KindStyles apply(const Scene& scene, const StyleChoice& choice, KindStyles base) {
  if (!choice.all.empty()) base = named(scene, choice.all, "style");
  if (!choice.silhouette.empty()) base.silhouette = named(scene, choice.silhouette, "silhouette-style").silhouette;
  if (!choice.border.empty()) base.border = named(scene, choice.border, "border-style").border;
  if (!choice.crease.empty()) base.crease = named(scene, choice.crease, "crease-style").crease;
  if (!choice.hidden.empty()) base.hidden = named(scene, choice.hidden, "hidden-style").hidden;
  return base;
}

}  // namespace

StyleOptions resolve_styles(const Scene& scene) {
  StyleOptions opt;
  opt.clean_outlines = scene.frame.style.clean_outlines;
  opt.enabled = any_choice(scene.line_styles);
  opt.styles = apply(scene, scene.line_styles, opt.styles);
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const StyleChoice& c = scene.meshes[m].style;
    if (!any_choice(c) && c.hidden.empty()) continue;
    opt.enabled = opt.enabled || any_choice(c);  // a hidden-style alone leaves the plain lines
    opt.per_mesh[uint32_t(m)] = apply(scene, c, opt.styles);
  }
  if (!scene.style_preset.empty()) {  // --style: the preset for every mesh and kind (and hidden)
    opt.enabled = true;
    opt.styles = style_preset(scene.style_preset);
    opt.per_mesh.clear();
  }
  return opt;
}

FrameOptions frame_options(const Scene& scene) {
  FrameOptions opt = scene.frame;
  opt.style = resolve_styles(scene);
  if (opt.plot.enabled) plotter_styles(opt.style, opt.hatch);  // centerlines, opaque
  return opt;
}

}  // namespace inkline
